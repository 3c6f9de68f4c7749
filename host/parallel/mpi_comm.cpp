#include "parallel/mpi_comm.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace hexsmooth {

void mpi_check(int status, const char* call) {
  if (status != MPI_SUCCESS)
    throw std::runtime_error(std::string(call) + " failed (" + std::to_string(status) + ")");
}

int message_size(size_t bytes) {
  if (bytes > size_t(INT32_MAX))
    throw std::runtime_error("a message between ranks of " + std::to_string(bytes) +
                             " bytes is over MPI's 2 GiB count; use more ranks or --per-rank");
  return int(bytes);
}

// Point to point rather than MPI_Gatherv, whose int displacements would cap the total at 2 GiB.
std::vector<std::vector<char>> gather_bytes(std::vector<char>& mine, int rank, int ranks) {
  int count = message_size(mine.size());
  std::vector<int> counts(ranks);
  mpi_check(MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD),
            "MPI_Gather");
  std::vector<std::vector<char>> out;
  if (rank != 0) {
    mpi_check(MPI_Send(mine.data(), count, MPI_BYTE, 0, 11, MPI_COMM_WORLD), "MPI_Send");
    return out;
  }
  out.resize(ranks);
  out[0] = mine;
  for (int r = 1; r < ranks; ++r) {
    out[r].resize(size_t(counts[r]));
    mpi_check(
        MPI_Recv(out[r].data(), counts[r], MPI_BYTE, r, 11, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  }
  return out;
}

}  // namespace hexsmooth
