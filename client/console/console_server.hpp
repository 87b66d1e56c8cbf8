#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <thread>

#include "client/console/frame_monitor.hpp"
#include "client/console/request_guard.hpp"
#include "client/console/session.hpp"

namespace httplib {
class Server;
struct Request;
struct Response;
}  // namespace httplib

namespace naoxcs::console {

/// Renders the red-mask view of a frame (the vision library's debug image), BGR.
using MaskRenderer = std::function<cv::Mat(const msg::CameraFrame&)>;

/// Where and how the console's HTTP server listens.
struct ServerConfig {
  std::string host = "127.0.0.1";  ///< loopback only by default: the console moves a robot
  int port = 8080;                 ///< 0 picks a free port (see ConsoleServer::port())
  std::filesystem::path web_root;  ///< the page's files; empty serves the API only
  int threads = 32;                ///< each viewer's two streams hold one thread each
  int jpeg_quality = 85;
  double max_stream_fps = 30.0;  ///< the MJPEG stream sends no more than this
  /// The secret every command carries (see RequestGuard); empty makes a fresh one each start.
  /// When given: at least 16 letters, digits, '-' or '_'.
  std::string token;

  /// Throws std::invalid_argument naming every bad field.
  void Validate() const;
};

/// The console's HTTP server: the page, the JSON API and the streams (see docs/console.md).
class ConsoleServer {
 public:
  /// `session` and `frames` must outlive the server. `mask` may be empty: the red-mask view then
  /// answers 404 with a message.
  ConsoleServer(Session& session, FrameMonitor& frames, ServerConfig config, MaskRenderer mask);
  ~ConsoleServer();
  ConsoleServer(const ConsoleServer&) = delete;
  ConsoleServer& operator=(const ConsoleServer&) = delete;

  /// Binds and starts serving on a thread of its own. Throws std::runtime_error when the port
  /// cannot be bound (the bind is exclusive: a second console on the same port fails here) or
  /// the web root is missing. Warns when the host is not loopback.
  void Start();

  /// Ends every stream and stops serving; called by the destructor.
  void Stop();

  /// The port it listens on (after Start()).
  int port() const { return port_; }

  /// This start's token (after Start()): commands carry it in X-Naoxcs-Token.
  const std::string& token() const { return token_; }

  /// The page's address (after Start()); beyond loopback it carries the token as `?token=`.
  std::string url() const;

  /// Gives the state's "frame" ({seq, bits, age_ms} of the newest frame) its 9 bits: `encode`
  /// turns a frame into the grid encoder's bits, so the page's overlay is the encoding of the
  /// frame it shows. Without one, "bits" is empty. Call before Start().
  void SetFrameEncoder(std::function<std::string(const msg::CameraFrame&)> encode);

  /// Streams (events, MJPEG) open right now.
  int open_streams() const { return open_streams_.load(); }

 private:
  void Routes();
  /// The session's state with the newest frame's {seq, bits, age_ms} as "frame".
  nlohmann::json StateJson();
  /// Lets a request in or answers it with the guard's refusal; serves the page itself.
  bool Guard(const httplib::Request& req, httplib::Response& res) const;
  /// The newest frame as JPEG, encoded once per frame and view; empty when there is no frame.
  std::shared_ptr<const std::string> Jpeg(const std::shared_ptr<const msg::CameraFrame>& frame,
                                          bool mask);

  Session& session_;
  FrameMonitor& frames_;
  const ServerConfig config_;
  const MaskRenderer mask_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  std::string token_;
  std::unique_ptr<RequestGuard> guard_;
  std::atomic<bool> stopping_{false};
  std::atomic<int> open_streams_{0};
  mutable std::atomic<std::uint64_t> pages_served_{0};  ///< numbers each page's first camera stream
  std::mutex jpeg_mutex_;
  struct CachedJpeg {
    std::uint64_t seq = 0;
    std::shared_ptr<const std::string> bytes;
  };
  std::function<std::string(const msg::CameraFrame&)> encode_;
  std::uint64_t bits_seq_ = 0;  // guarded by jpeg_mutex_
  std::string bits_;
  CachedJpeg plain_;
  CachedJpeg masked_;
};

}  // namespace naoxcs::console
