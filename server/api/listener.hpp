#pragma once
#include <memory>

#include "common/result.hpp"

namespace armd::api {

struct ServerState;

// Binds config.address:config.port and accepts until the acceptor closes. Error listen_failed.
Status start_listener(const std::shared_ptr<ServerState>& state);

}  // namespace armd::api
