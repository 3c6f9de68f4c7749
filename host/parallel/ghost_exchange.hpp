// host/parallel: the ghost exchange of a local part. After a sub-pass every rank sends the values
// of the owned nodes its neighbours hold and receives those of its ghosts, over the Communicator.
// Values are typed: three doubles per node for coordinates, an int per node for colours, a byte
// per node for set membership; each travels as its own bytes, so doubles arrive bit for bit.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "parallel/communicator.hpp"

namespace hexsmooth {

class GhostExchange {
 public:
  // The set id of an exchange of every ghost (SubPassPlan::kAllNodes).
  static constexpr int kAllNodes = -1;

  // Over `nodes` local nodes. neighbours[i]: a rank; send[i] / recv[i]: the local nodes sent to it
  // / received from it, in global-id order on both sides (LocalPart's lists). No neighbours (one
  // rank): every exchange is empty.
  GhostExchange(Communicator& comm, int32_t nodes, const std::vector<int>& neighbours,
                const std::vector<std::vector<int32_t>>& send,
                const std::vector<std::vector<int32_t>>& recv);

  Communicator& comm() const { return comm_; }

  // The smoother's sub-pass node sets, SubPassPlan::sets(): set ids are indices into this list.
  // A sub-pass moves only its set's nodes, so its exchange moves only those. Which ghosts are in
  // a set is the owner's knowledge: one exchange of membership bytes per set tells every rank, so
  // both sides of each message filter their lists (in global-id order) the same way.
  void define_sets(const std::vector<std::vector<int32_t>>& sets);

  // The local nodes this rank sends (owned nodes other ranks hold) and receives (its ghosts)
  // after a sub-pass of `set`, each once, so that a device backend moves only those.
  const std::vector<int32_t>& send_nodes(int set) const { return of(set).send; }
  const std::vector<int32_t>& recv_nodes(int set) const { return of(set).recv; }

  // send: `width` values of each send node in turn; recv gets the same for each receive node.
  template <class T>
  void exchange_packed(int set, const std::vector<T>& send, std::vector<T>& recv, int width = 3);
  // On whole per-node arrays: ghosts take their owners' values.
  template <class T>
  void exchange(std::vector<T>& values, int set = kAllNodes);
  void exchange(std::vector<double>& x, std::vector<double>& y, std::vector<double>& z,
                int set = kAllNodes);

  // Sent by this rank since define_sets (the figures count the smoothing passes, not setup).
  int64_t exchanges = 0, messages = 0, bytes = 0;

 private:
  // The nodes one exchange moves: per neighbour, what is sent (as places in `send`, the sorted
  // union) and how many are received (`recv`: the neighbours' ghosts one after the other).
  struct Lists {
    std::vector<int32_t> send, recv;
    std::vector<std::vector<int32_t>> send_at;
    std::vector<size_t> recv_count;
  };
  static Lists lists(const std::vector<std::vector<int32_t>>& send,
                     const std::vector<std::vector<int32_t>>& recv);
  const Lists& of(int set) const { return set < 0 ? all_ : sets_.at(size_t(set)); }
  // One message per neighbour: node_bytes per node listed.
  void exchange_bytes(const Lists& l, const char* send, char* recv, size_t node_bytes);

  Communicator& comm_;
  int32_t nodes_;
  std::vector<int> neighbours_;
  std::vector<std::vector<int32_t>> send_, recv_;
  Lists all_;
  std::vector<Lists> sets_;
};

template <class T>
void GhostExchange::exchange_packed(int set, const std::vector<T>& send, std::vector<T>& recv,
                                    int width) {
  const Lists& l = of(set);
  recv.resize(size_t(width) * l.recv.size());
  exchange_bytes(l, reinterpret_cast<const char*>(send.data()),
                 reinterpret_cast<char*>(recv.data()), sizeof(T) * size_t(width));
}

template <class T>
void GhostExchange::exchange(std::vector<T>& values, int set) {
  std::vector<T> send, recv;
  send.reserve(send_nodes(set).size());
  for (int32_t n : send_nodes(set)) send.push_back(values[n]);
  exchange_packed(set, send, recv, 1);
  const std::vector<int32_t>& in = recv_nodes(set);
  for (size_t i = 0; i < in.size(); ++i) values[in[i]] = recv[i];
}

}  // namespace hexsmooth
