// host/parallel: the Communicator of a run under mpirun, over MPI_COMM_WORLD (built only where
// MPI is found). Every MPI return is checked.
#pragma once

#include "parallel/communicator.hpp"

namespace hexsmooth {

// Launched by mpirun (Open MPI sets OMPI_COMM_WORLD_SIZE): the CLI then runs under MPI.
bool launched_by_mpirun();

// Throws std::runtime_error naming the call unless status is MPI_SUCCESS.
void mpi_check(int status, const char* call);
// bytes as an MPI count; throws std::runtime_error beyond 2 GiB.
int message_size(size_t bytes);

// MPI_Init in the constructor, MPI_Finalize in the destructor; abort() ends every rank.
class MpiCommunicator final : public Communicator {
 public:
  MpiCommunicator(int* argc, char*** argv);
  ~MpiCommunicator() override;
  MpiCommunicator(const MpiCommunicator&) = delete;
  MpiCommunicator& operator=(const MpiCommunicator&) = delete;

  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  bool distributed() const override { return true; }
  int rank_on_machine() override;
  void allreduce(int64_t* values, size_t count, Op op) override;
  void allreduce(double* values, size_t count, Op op) override;
  void max_bytes(std::vector<uint8_t>& values) override;
  std::vector<char> allgather(const std::vector<char>& mine) override;
  std::vector<std::vector<char>> gather(const std::vector<char>& mine) override;
  void exchange(const std::vector<Outgoing>& send, const std::vector<Incoming>& recv) override;
  // Any rank's failure ends every rank at once (MPI_Abort) with this exit code.
  [[noreturn]] void abort(int code);

 private:
  int rank_ = 0, ranks_ = 1;
};

}  // namespace hexsmooth
