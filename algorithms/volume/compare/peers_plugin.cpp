// The peer-mesher plugin's entry point (peers.hpp).

#include "peers.hpp"

extern "C" __attribute__((visibility("default"))) const tetfront::compare::PeerApi*
tetfront_peers_api() {
  static const tetfront::compare::PeerApi api{tetfront::compare::kPeerAbi,
                                              &tetfront::compare::run_gmsh,
                                              &tetfront::compare::run_netgen};
  return &api;
}
