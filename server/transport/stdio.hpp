// The production read and write functions for framing.hpp: standard input and output as raw file
// descriptors. Raw read(2)/write(2) rather than iostreams or stdio, because the framing needs
// exact byte counts with no text-mode translation, no locale and no hidden buffering that could
// hold back a reply the client is waiting for.
#pragma once

#include "server/transport/framing.hpp"

namespace mgf::lsp {

// Reads from file descriptor 0. Retries on EINTR; any other error counts as end of input.
ReadFunction stdin_reader();

// Writes whole messages to file descriptor 1, retrying short writes and EINTR. A write error
// (the client has gone: EPIPE) makes later writes no-ops; the caller is expected to ignore SIGPIPE.
WriteFunction stdout_writer();

}  // namespace mgf::lsp
