#pragma once

#include <cstdint>
#include <string>

namespace naoxcs::client {

/// A random, non-zero 64-bit session id (from std::random_device), drawn once per link.
std::uint64_t NewSessionId();

/// What a session announces as lease holder: "<role> on <host> pid <pid> session 0x<id>".
std::string SessionHolder(const std::string& role, std::uint64_t session_id);

/// The first seq a new session sends: above the last one the server answered (so a frame left
/// from an earlier session never passes as an answer), restarting at 1 where counting on would
/// come near the end of the 64-bit range (a session that sent 2^64-1 must not make the next one
/// wrap to the invalid seq 0). The server judges seqs per session, so a restart is accepted.
std::uint64_t FirstCommandSeq(std::uint64_t last_state_seq, std::uint64_t last_frame_seq);

}  // namespace naoxcs::client
