#include "parallel/communicator.hpp"

#include <stdexcept>

namespace hexsmooth {

void SerialCommunicator::exchange(const std::vector<Outgoing>& send,
                                  const std::vector<Incoming>& recv) {
  if (!send.empty() || !recv.empty())
    throw std::logic_error("a run on one rank has no neighbour to exchange with");
}

Communicator& one_rank() {
  static SerialCommunicator serial;
  return serial;
}

}  // namespace hexsmooth
