#include "parallel/mpi_comm.hpp"

#include <stdexcept>
#include <string>

namespace hexsmooth {

void mpi_check(int status, const char* call) {
  if (status != MPI_SUCCESS)
    throw std::runtime_error(std::string(call) + " failed (" + std::to_string(status) + ")");
}

std::vector<std::vector<char>> gather_bytes(std::vector<char>& mine, int rank, int ranks) {
  int count = int(mine.size());
  std::vector<int> counts(ranks), offsets(ranks, 0);
  mpi_check(MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD),
            "MPI_Gather");
  std::vector<char> all;
  if (rank == 0) {
    for (int r = 1; r < ranks; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    all.resize(size_t(offsets[ranks - 1]) + counts[ranks - 1]);
  }
  mpi_check(MPI_Gatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), offsets.data(),
                        MPI_BYTE, 0, MPI_COMM_WORLD),
            "MPI_Gatherv");
  std::vector<std::vector<char>> out;
  if (rank == 0)
    for (int r = 0; r < ranks; ++r)
      out.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  return out;
}

}  // namespace hexsmooth
