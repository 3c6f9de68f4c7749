#include "parallel/ghost_exchange.hpp"

#include <algorithm>

namespace hexsmooth {

GhostExchange::GhostExchange(Communicator& comm, int32_t nodes, const std::vector<int>& neighbours,
                             const std::vector<std::vector<int32_t>>& send,
                             const std::vector<std::vector<int32_t>>& recv)
    : comm_(comm),
      nodes_(nodes),
      neighbours_(neighbours),
      send_(send),
      recv_(recv),
      all_(lists(send, recv)) {}

void GhostExchange::define_sets(const std::vector<std::vector<int32_t>>& sets) {
  sets_.clear();
  for (const auto& set : sets) {
    std::vector<uint8_t> in(size_t(nodes_), 0);
    for (int32_t n : set) in[n] = 1;
    exchange(in);
    std::vector<std::vector<int32_t>> send(send_.size()), recv(recv_.size());
    for (size_t i = 0; i < send_.size(); ++i) {
      for (int32_t n : send_[i])
        if (in[n]) send[i].push_back(n);
      for (int32_t n : recv_[i])
        if (in[n]) recv[i].push_back(n);
    }
    sets_.push_back(lists(send, recv));
  }
  exchanges = messages = bytes = 0;
}

void GhostExchange::exchange(std::vector<double>& x, std::vector<double>& y, std::vector<double>& z,
                             int set) {
  std::vector<double> send, recv;
  send.reserve(3 * send_nodes(set).size());
  for (int32_t n : send_nodes(set)) send.insert(send.end(), {x[n], y[n], z[n]});
  exchange_packed(set, send, recv);
  const std::vector<int32_t>& in = recv_nodes(set);
  for (size_t i = 0; i < in.size(); ++i)
    x[in[i]] = recv[3 * i], y[in[i]] = recv[3 * i + 1], z[in[i]] = recv[3 * i + 2];
}

void GhostExchange::exchange_bytes(const Lists& l, const char* send, char* recv,
                                   size_t node_bytes) {
  const size_t k = neighbours_.size();
  std::vector<std::vector<char>> out(k);
  std::vector<Communicator::Outgoing> outgoing;
  std::vector<Communicator::Incoming> incoming;
  size_t at = 0;
  for (size_t i = 0; i < k; ++i) {  // ghosts from neighbour i land in recv, in list order
    incoming.push_back({neighbours_[i], recv + at, node_bytes * l.recv_count[i]});
    at += node_bytes * l.recv_count[i];
    for (int32_t j : l.send_at[i])
      out[i].insert(out[i].end(), send + node_bytes * size_t(j), send + node_bytes * size_t(j + 1));
    outgoing.push_back({neighbours_[i], out[i].data(), out[i].size()});
  }
  comm_.exchange(outgoing, incoming);
  ++exchanges;
  for (size_t i = 0; i < k; ++i) messages += 1, bytes += int64_t(out[i].size());
}

GhostExchange::Lists GhostExchange::lists(const std::vector<std::vector<int32_t>>& send,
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

}  // namespace hexsmooth
