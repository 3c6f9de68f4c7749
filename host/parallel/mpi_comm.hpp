// host/parallel: the MPI side of a distributed run: the ghost exchange and reductions the
// smoother calls between kernel launches, the collectives generation needs, and gathering bytes
// on rank 0. Every MPI return is checked.
#pragma once

#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "backend/backend.hpp"
#include "generate/overlay_grid.hpp"
#include "parallel/local_part.hpp"

namespace hexsmooth {

// Throws std::runtime_error naming the call unless status is MPI_SUCCESS.
void mpi_check(int status, const char* call);
// bytes as an MPI count; throws std::runtime_error beyond 2 GiB.
int message_size(size_t bytes);

class MpiHooks final : public ParallelHooks {
 public:
  explicit MpiHooks(const LocalPart& lp) : lp_(lp) { all_ = lists(lp.send, lp.recv); }

  // Which ghosts are in each set is the owner's knowledge: one exchange of membership flags per
  // set tells every rank, so both sides of each message filter their lists (in global-id order)
  // the same way.
  void define_sets(const std::vector<std::vector<int32_t>>& sets) override {
    const size_t nn = lp_.owned_node.size();
    sets_.clear();
    for (const auto& set : sets) {
      std::vector<double> in(nn, 0.0), unused_y(nn, 0.0), unused_z(nn, 0.0);
      for (int32_t n : set) in[n] = 1.0;
      exchange(in, unused_y, unused_z);
      std::vector<std::vector<int32_t>> send(lp_.send.size()), recv(lp_.recv.size());
      for (size_t i = 0; i < lp_.send.size(); ++i) {
        for (int32_t n : lp_.send[i])
          if (in[n] != 0.0) send[i].push_back(n);
        for (int32_t n : lp_.recv[i])
          if (in[n] != 0.0) recv[i].push_back(n);
      }
      sets_.push_back(lists(send, recv));
    }
    exchanges = messages = bytes = 0;  // the figures count the smoothing passes, not setup
  }
  const std::vector<int32_t>& send_nodes(int set) const override { return of(set).send; }
  const std::vector<int32_t>& recv_nodes(int set) const override { return of(set).recv; }

  void exchange_packed(int set, const std::vector<double>& send,
                       std::vector<double>& recv) override {
    const Lists& l = of(set);
    const size_t k = lp_.neighbours.size();
    std::vector<std::vector<double>> out(k);
    recv.resize(3 * l.recv.size());
    std::vector<MPI_Request> requests(2 * k);
    size_t at = 0;
    for (size_t i = 0; i < k; ++i) {  // ghosts from neighbour i land in recv, in list order
      mpi_check(MPI_Irecv(recv.data() + at, int(3 * l.recv_count[i]), MPI_DOUBLE, lp_.neighbours[i],
                          7, MPI_COMM_WORLD, &requests[i]),
                "MPI_Irecv");
      at += 3 * l.recv_count[i];
      for (int32_t j : l.send_at[i])
        out[i].insert(out[i].end(), &send[3 * size_t(j)], &send[3 * size_t(j)] + 3);
      mpi_check(MPI_Isend(out[i].data(), int(out[i].size()), MPI_DOUBLE, lp_.neighbours[i], 7,
                          MPI_COMM_WORLD, &requests[k + i]),
                "MPI_Isend");
    }
    mpi_check(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE),
              "MPI_Waitall");
    ++exchanges;
    for (size_t i = 0; i < k; ++i) messages += 1, bytes += 8 * int64_t(out[i].size());
  }
  int64_t sum(int64_t v) override {
    long long in = v, out = 0;
    mpi_check(MPI_Allreduce(&in, &out, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
    return out;
  }
  double max(double v) override { return reduce(v, MPI_MAX); }
  int64_t exchanges = 0, messages = 0, bytes = 0;  // sent by this rank
  double min(double v) override { return reduce(v, MPI_MIN); }

 private:
  double reduce(double v, MPI_Op op) {
    double out = 0;
    mpi_check(MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, op, MPI_COMM_WORLD), "MPI_Allreduce");
    return out;
  }
  // The nodes one exchange moves: per neighbour, what is sent (as places in `send`, the sorted
  // union) and how many are received (`recv`: the neighbours' ghosts one after the other).
  struct Lists {
    std::vector<int32_t> send, recv;
    std::vector<std::vector<int32_t>> send_at;
    std::vector<size_t> recv_count;
  };
  static Lists lists(const std::vector<std::vector<int32_t>>& send,
                     const std::vector<std::vector<int32_t>>& recv) {
    Lists l;
    for (const auto& list : send) l.send.insert(l.send.end(), list.begin(), list.end());
    std::sort(l.send.begin(), l.send.end());
    l.send.erase(std::unique(l.send.begin(), l.send.end()), l.send.end());
    for (const auto& list : send) {
      l.send_at.emplace_back();
      for (int32_t n : list)
        l.send_at.back().push_back(
            int32_t(std::lower_bound(l.send.begin(), l.send.end(), n) - l.send.begin()));
    }
    for (const auto& list : recv) {
      l.recv.insert(l.recv.end(), list.begin(), list.end());
      l.recv_count.push_back(list.size());
    }
    return l;
  }
  const Lists& of(int set) const { return set < 0 ? all_ : sets_.at(size_t(set)); }

  const LocalPart& lp_;
  Lists all_;
  std::vector<Lists> sets_;
};

class MpiGenerationComm final : public GenerationComm {
 public:
  MpiGenerationComm() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  }
  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  void max_bytes(std::vector<uint8_t>& v) override {
    constexpr size_t kChunk = size_t(1) << 30;  // MPI counts are int
    for (size_t at = 0; at < v.size(); at += kChunk)
      mpi_check(MPI_Allreduce(MPI_IN_PLACE, v.data() + at, int(std::min(kChunk, v.size() - at)),
                              MPI_UNSIGNED_CHAR, MPI_MAX, MPI_COMM_WORLD),
                "MPI_Allreduce");
  }
  std::vector<char> allgather(std::vector<char>& mine) override {
    int count = message_size(mine.size());
    std::vector<int> counts(ranks_), offsets(ranks_, 0);
    mpi_check(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD),
              "MPI_Allgather");
    int64_t total = 0;  // the records of the whole boundary: small, but checked
    for (int r = 0; r < ranks_; ++r) total += counts[r];
    message_size(size_t(total));
    for (int r = 1; r < ranks_; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    std::vector<char> all(size_t(offsets[ranks_ - 1]) + counts[ranks_ - 1]);
    mpi_check(MPI_Allgatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(),
                             offsets.data(), MPI_BYTE, MPI_COMM_WORLD),
              "MPI_Allgatherv");
    return all;
  }

 private:
  int rank_ = 0, ranks_ = 1;
};

// Every rank's bytes, on rank 0 (elsewhere empty).
std::vector<std::vector<char>> gather_bytes(std::vector<char>& mine, int rank, int ranks);

}  // namespace hexsmooth
