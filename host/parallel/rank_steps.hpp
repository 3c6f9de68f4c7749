// host/parallel: the steps a run adds to share its mesh among ranks, each a plain step on one
// rank: the local part (the whole mesh), the whole mesh's quality (the local one), the output
// pieces and their gathering on rank 0 (the local mesh as it is).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "backend/backend.hpp"
#include "mesh/boundary_model.hpp"
#include "parallel/communicator.hpp"
#include "parallel/local_part.hpp"
#include "quality/quality.hpp"

namespace hexsmooth {

// This rank's local part of `mesh` given each hex's rank (build_local_part); on one rank the whole
// mesh as it is (every node owned, one in no hex too, no neighbours).
LocalPart local_part(const HexMesh& mesh, const std::vector<int32_t>& hex_part, Communicator& comm);

// The geometry model on the local part's nodes (model is indexed like the whole mesh).
BoundaryModel local_model(const BoundaryModel& model, const LocalPart& lp);

// The quality of the hexes this rank owns in `local` (the local part's mesh, perhaps smoothed),
// combined over all ranks, on rank 0.
QualitySummary global_summary(const HexMesh& local, const LocalPart& lp, double threshold,
                              Communicator& comm);

// Under mpirun with --backend opencl, one OpenCL device per rank where a machine has several (the
// rank's index among the ranks on its machine, modulo the device count), unless a device was
// asked for. (--backend auto spreads the ranks over the GPUs itself: resolve_backend.)
void one_device_per_rank(BackendChoice& choice, Communicator& comm);

// Fault injection for the tests: HEXSMOOTH_FAIL_RANK=R makes rank R fail here.
void fail_if_asked(const Communicator& comm);

// The end of a run: with per_rank_base, each rank writes its piece (Exodus with Nemesis maps),
// renamed into place only once every rank has; with merge, rank 0 gets the whole smoothed mesh
// in global-id order (returned; empty elsewhere). `mesh` is the mesh the local part was cut from,
// `lp` holds the smoothed local mesh. On one rank the merged mesh is the local one, moved out.
HexMesh finish_pieces(const HexMesh& mesh, LocalPart& lp, Communicator& comm,
                      const std::string& per_rank_base, bool merge);

}  // namespace hexsmooth
