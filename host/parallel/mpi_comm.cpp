#include "parallel/mpi_comm.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace hexsmooth {

bool launched_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr; }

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

namespace {

constexpr int kGhostTag = 7, kGatherTag = 11;

MPI_Op mpi_op(Communicator::Op op) {
  switch (op) {
    case Communicator::Op::kSum:
      return MPI_SUM;
    case Communicator::Op::kMin:
      return MPI_MIN;
    case Communicator::Op::kMax:
      return MPI_MAX;
  }
  return MPI_OP_NULL;
}

}  // namespace

MpiCommunicator::MpiCommunicator(int* argc, char*** argv) {
  MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
}

MpiCommunicator::~MpiCommunicator() { MPI_Finalize(); }

void MpiCommunicator::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);  // MPI_Abort does not return; this keeps [[noreturn]] honest
}

int MpiCommunicator::rank_on_machine() {
  MPI_Comm machine;
  mpi_check(
      MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &machine),
      "MPI_Comm_split_type");
  int local_rank = 0;
  mpi_check(MPI_Comm_rank(machine, &local_rank), "MPI_Comm_rank");
  MPI_Comm_free(&machine);
  return local_rank;
}

void MpiCommunicator::allreduce(int64_t* values, size_t count, Op op) {
  static_assert(sizeof(long long) == sizeof(int64_t), "int64_t travels as MPI_LONG_LONG");
  mpi_check(MPI_Allreduce(MPI_IN_PLACE, values, message_size(count), MPI_LONG_LONG, mpi_op(op),
                          MPI_COMM_WORLD),
            "MPI_Allreduce");
}

void MpiCommunicator::allreduce(double* values, size_t count, Op op) {
  if (op == Op::kSum) throw std::logic_error("a sum of doubles depends on the rank order");
  mpi_check(MPI_Allreduce(MPI_IN_PLACE, values, message_size(count), MPI_DOUBLE, mpi_op(op),
                          MPI_COMM_WORLD),
            "MPI_Allreduce");
}

void MpiCommunicator::max_bytes(std::vector<uint8_t>& v) {
  constexpr size_t kChunk = size_t(1) << 30;  // MPI counts are int
  for (size_t at = 0; at < v.size(); at += kChunk)
    mpi_check(MPI_Allreduce(MPI_IN_PLACE, v.data() + at, int(std::min(kChunk, v.size() - at)),
                            MPI_UNSIGNED_CHAR, MPI_MAX, MPI_COMM_WORLD),
              "MPI_Allreduce");
}

std::vector<char> MpiCommunicator::allgather(const std::vector<char>& mine) {
  int count = message_size(mine.size());
  std::vector<int> counts(ranks_), offsets(ranks_, 0);
  mpi_check(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD),
            "MPI_Allgather");
  int64_t total = 0;  // the records of the whole boundary: small, but checked
  for (int r = 0; r < ranks_; ++r) total += counts[r];
  message_size(size_t(total));
  for (int r = 1; r < ranks_; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<char> all(size_t(offsets[ranks_ - 1]) + counts[ranks_ - 1]);
  mpi_check(MPI_Allgatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), offsets.data(),
                           MPI_BYTE, MPI_COMM_WORLD),
            "MPI_Allgatherv");
  return all;
}

// Point to point rather than MPI_Gatherv, whose int displacements would cap the total at 2 GiB.
std::vector<std::vector<char>> MpiCommunicator::gather(const std::vector<char>& mine) {
  int count = message_size(mine.size());
  std::vector<int> counts(ranks_);
  mpi_check(MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD),
            "MPI_Gather");
  std::vector<std::vector<char>> out;
  if (rank_ != 0) {
    mpi_check(MPI_Send(mine.data(), count, MPI_BYTE, 0, kGatherTag, MPI_COMM_WORLD), "MPI_Send");
    return out;
  }
  out.resize(ranks_);
  out[0] = mine;
  for (int r = 1; r < ranks_; ++r) {
    out[r].resize(size_t(counts[r]));
    mpi_check(MPI_Recv(out[r].data(), counts[r], MPI_BYTE, r, kGatherTag, MPI_COMM_WORLD,
                       MPI_STATUS_IGNORE),
              "MPI_Recv");
  }
  return out;
}

void MpiCommunicator::exchange(const std::vector<Outgoing>& send,
                               const std::vector<Incoming>& recv) {
  std::vector<MPI_Request> requests(recv.size() + send.size());
  for (size_t i = 0; i < recv.size(); ++i)
    mpi_check(MPI_Irecv(recv[i].data, message_size(recv[i].bytes), MPI_BYTE, recv[i].rank,
                        kGhostTag, MPI_COMM_WORLD, &requests[i]),
              "MPI_Irecv");
  for (size_t i = 0; i < send.size(); ++i)
    mpi_check(MPI_Isend(send[i].data, message_size(send[i].bytes), MPI_BYTE, send[i].rank,
                        kGhostTag, MPI_COMM_WORLD, &requests[recv.size() + i]),
              "MPI_Isend");
  mpi_check(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
}

}  // namespace hexsmooth
