// host/parallel: the one communicator of a run. Generation, colouring, smoothing and the drivers
// speak to the other ranks only through it; a serial run is a run on one rank
// (SerialCommunicator), a run under mpirun uses MpiCommunicator (parallel/mpi_comm.hpp, built
// only with MPI). This header needs nothing but the C++ library, so the lower layers include it.
// Every operation is collective (every rank calls it, in the same order) except rank/ranks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hexsmooth {

class Communicator {
 public:
  enum class Op { kSum, kMin, kMax };
  // One message to or from a neighbour rank: bytes the caller owns and sizes.
  struct Outgoing {
    int rank;
    const void* data;
    size_t bytes;
  };
  struct Incoming {
    int rank;
    void* data;
    size_t bytes;
  };

  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  // A run under mpirun, even on one rank: it keeps that contract (an input and -o required,
  // pieces per rank, the distributed summary). False for the serial communicator.
  virtual bool distributed() const = 0;
  // This rank's index among the ranks on its machine (one device per rank where there are several).
  virtual int rank_on_machine() = 0;

  // Element-wise over the ranks, in place. Only exact operations: integer sums, minima and maxima
  // give the same bits in any order; a sum of doubles would not, so there is none.
  virtual void allreduce(int64_t* values, size_t count, Op op) = 0;
  virtual void allreduce(double* values, size_t count, Op op) = 0;  // kMin or kMax
  virtual void max_bytes(std::vector<uint8_t>& values) = 0;
  // Every rank's bytes, one after the other in rank order, on every rank.
  virtual std::vector<char> allgather(const std::vector<char>& mine) = 0;
  // Every rank's bytes on rank 0, one vector per rank (empty elsewhere).
  virtual std::vector<std::vector<char>> gather(const std::vector<char>& mine) = 0;
  // Point to point with neighbour ranks: each send goes to its rank, each recv is filled from its
  // rank (the sizes agreed beforehand, as the ghost lists do). The ghost exchange's transport.
  virtual void exchange(const std::vector<Outgoing>& send, const std::vector<Incoming>& recv) = 0;

  int64_t sum(int64_t v) { return reduced(v, Op::kSum); }
  int64_t min(int64_t v) { return reduced(v, Op::kMin); }
  int64_t max(int64_t v) { return reduced(v, Op::kMax); }
  double min(double v) { return reduced(v, Op::kMin); }
  double max(double v) { return reduced(v, Op::kMax); }
  bool any(bool b) { return max(int64_t(b)) != 0; }
  bool all(bool b) { return min(int64_t(b)) != 0; }

 private:
  template <class T>
  T reduced(T v, Op op) {
    allreduce(&v, 1, op);
    return v;
  }
};

// One rank that owns everything: reductions and gathers return the value given; there is no
// neighbour to exchange with.
class SerialCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int ranks() const override { return 1; }
  bool distributed() const override { return false; }
  int rank_on_machine() override { return 0; }
  void allreduce(int64_t*, size_t, Op) override {}
  void allreduce(double*, size_t, Op) override {}
  void max_bytes(std::vector<uint8_t>&) override {}
  std::vector<char> allgather(const std::vector<char>& mine) override { return mine; }
  std::vector<std::vector<char>> gather(const std::vector<char>& mine) override { return {mine}; }
  // Throws std::logic_error for any message: one rank has no neighbour.
  void exchange(const std::vector<Outgoing>& send, const std::vector<Incoming>& recv) override;
};

// A serial communicator for code that runs on one process without being told (the default of
// generation and of the tests).
Communicator& one_rank();

}  // namespace hexsmooth
