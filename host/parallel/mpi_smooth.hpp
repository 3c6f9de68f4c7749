#pragma once

#include "cli/commands.hpp"

namespace hexsmooth {

// Launched by mpirun (Open MPI sets OMPI_COMM_WORLD_SIZE): the CLI then runs under MPI.
bool launched_by_mpirun();

// `hexsmooth smooth` on every rank of MPI_COMM_WORLD: METIS decomposition, owned nodes and two
// ghost layers per rank, ghost exchange after every sub-pass, global reductions; rank 0 writes
// the merged mesh in global-id order. Either backend; with OpenCL the exchange goes through the
// host.
int run_smooth_mpi(SmoothArgs args);
// `hexsmooth mesh` under mpirun: with the grid decomposition each rank generates its block of the
// overlay grid and a halo (with METIS, the whole mesh), then it is smoothed as above.
int run_mesh_mpi(MeshArgs args);

}  // namespace hexsmooth
