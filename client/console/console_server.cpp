#include "client/console/console_server.hpp"

#include <httplib.h>

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "client/console/command_error.hpp"
#include "client/console/encode_jpeg.hpp"
#include "client/vision/red_grid_encoder.hpp"
#include "common/log.hpp"

namespace naoxcs::console {

using nlohmann::json;

namespace {

constexpr const char* kBoundary = "naoxcsframe";
constexpr auto kEventInterval = std::chrono::milliseconds(100);
constexpr auto kEventHeartbeat = std::chrono::milliseconds(1000);

void SendJson(httplib::Response& res, const json& body, int status = 200) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(body.dump(), "application/json");
}

void SendError(httplib::Response& res, int status, const std::string& message) {
  SendJson(res, {{"error", message}, {"status", status}}, status);
}

// Counts a stream while it is open, so a test can see viewers come and go.
class StreamGuard {
 public:
  explicit StreamGuard(std::atomic<int>& count) : count_(count) { ++count_; }
  ~StreamGuard() { --count_; }
  StreamGuard(const StreamGuard&) = delete;
  StreamGuard& operator=(const StreamGuard&) = delete;

 private:
  std::atomic<int>& count_;
};

}  // namespace

void ServerConfig::Validate() const {
  std::ostringstream bad;
  if (host.empty()) bad << "; host must not be empty";
  if (port < 0 || port > 65535) bad << "; port must be in [0, 65535] (got " << port << ")";
  if (threads < 4 || threads > 256) bad << "; threads must be in [4, 256] (got " << threads << ")";
  if (jpeg_quality < 1 || jpeg_quality > 100) {
    bad << "; jpeg_quality must be in [1, 100] (got " << jpeg_quality << ")";
  }
  if (!(max_stream_fps > 0.0 && max_stream_fps <= 120.0)) {
    bad << "; max_stream_fps must be in (0, 120] (got " << max_stream_fps << ")";
  }
  const std::string text = bad.str();
  if (!text.empty())
    throw std::invalid_argument("invalid console server config: " + text.substr(2));
}

ConsoleServer::ConsoleServer(Session& session, FrameMonitor& frames, ServerConfig config,
                             MaskRenderer mask)
    : session_(session),
      frames_(frames),
      config_(std::move(config)),
      mask_(std::move(mask)),
      server_(std::make_unique<httplib::Server>()) {
  config_.Validate();
}

ConsoleServer::~ConsoleServer() {
  Stop();
}

void ConsoleServer::Start() {
  if (!config_.web_root.empty()) {
    if (!std::filesystem::is_regular_file(config_.web_root / "index.html")) {
      throw std::runtime_error("console web root " + config_.web_root.string() +
                               " has no index.html (build the naoxcs_console_web target, or pass "
                               "--web-root)");
    }
    server_->set_mount_point("/", config_.web_root.string());
  }
  const int threads = config_.threads;
  server_->new_task_queue = [threads] {
    return new httplib::ThreadPool(static_cast<std::size_t>(threads));
  };
  server_->set_payload_max_length(1 << 20);
  Routes();
  if (config_.port == 0) {
    port_ = server_->bind_to_any_port(config_.host);
    if (port_ <= 0) throw std::runtime_error("cannot bind the console to " + config_.host);
  } else {
    if (!server_->bind_to_port(config_.host, config_.port)) {
      throw std::runtime_error("cannot bind the console to " + config_.host + ":" +
                               std::to_string(config_.port) + " (is the port in use?)");
    }
    port_ = config_.port;
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  NAOXCS_LOG(kInfo, "console listening on http://" << config_.host << ":" << port_ << "/");
}

void ConsoleServer::Stop() {
  stopping_.store(true);
  if (server_) server_->stop();
  if (thread_.joinable()) thread_.join();
}

std::shared_ptr<const std::string> ConsoleServer::Jpeg(
    const std::shared_ptr<const msg::CameraFrame>& frame, bool mask) {
  if (frame == nullptr) return nullptr;
  {
    std::lock_guard lock(jpeg_mutex_);
    const CachedJpeg& cached = mask ? masked_ : plain_;
    if (cached.bytes && cached.seq == frame->seq) return cached.bytes;
  }
  // Encoded outside the lock: two viewers may encode the same frame once each, never block.
  cv::Mat image = mask ? mask_(*frame) : vision::FrameToBgr(*frame);
  auto bytes = std::make_shared<const std::string>(EncodeJpeg(image, config_.jpeg_quality));
  std::lock_guard lock(jpeg_mutex_);
  CachedJpeg& cached = mask ? masked_ : plain_;
  cached.seq = frame->seq;
  cached.bytes = bytes;
  return bytes;
}

void ConsoleServer::Routes() {
  httplib::Server& s = *server_;

  s.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string message = "internal error";
        try {
          std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          message = e.what();
        } catch (...) {
        }
        SendError(res, 500, message);
      });

  s.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
    SendJson(res, session_.State());
  });

  s.Get("/api/commands", [](const httplib::Request&, httplib::Response& res) {
    SendJson(res, Session::CommandList());
  });

  s.Get("/api/trials", [this](const httplib::Request& req, httplib::Response& res) {
    std::uint32_t since = 0;
    if (req.has_param("since")) {
      const std::string v = req.get_param_value("since");
      try {
        std::size_t used = 0;
        const unsigned long n = std::stoul(v, &used);
        if (used != v.size()) throw std::invalid_argument(v);
        since = static_cast<std::uint32_t>(n);
      } catch (const std::exception&) {
        SendError(res, 400, "since must be a trial number (got '" + v + "')");
        return;
      }
    }
    SendJson(res, session_.Trials(since));
  });

  s.Get("/api/population", [this](const httplib::Request& req, httplib::Response& res) {
    json query = json::object();
    for (const auto& [key, value] : req.params) query[key] = value;
    try {
      SendJson(res, session_.Population(query));
    } catch (const CommandError& e) {
      SendError(res, e.status(), e.what());
    }
  });

  s.Get("/api/population/files", [this](const httplib::Request&, httplib::Response& res) {
    SendJson(res, session_.PopulationFiles());
  });

  s.Post(R"(/api/command/([A-Za-z0-9_-]+))",
         [this](const httplib::Request& req, httplib::Response& res) {
           json args = json::object();
           if (!req.body.empty()) {
             // Demanding JSON keeps a page from another origin from posting a plain form here.
             const std::string type = req.get_header_value("Content-Type");
             if (type.rfind("application/json", 0) != 0) {
               SendError(res, 415, "send the arguments as application/json");
               return;
             }
             try {
               args = json::parse(req.body);
             } catch (const json::parse_error& e) {
               SendError(res, 400, std::string("the body is not valid JSON: ") + e.what());
               return;
             }
           }
           try {
             SendJson(res, session_.Execute(req.matches[1].str(), args));
           } catch (const CommandError& e) {
             SendError(res, e.status(), e.what());
           }
         });

  s.Get("/api/frame.jpg", [this](const httplib::Request& req, httplib::Response& res) {
    const bool mask = req.get_param_value("mask") == "1";
    if (mask && !mask_) {
      SendError(res, 404, "the red-mask view is not available in this client");
      return;
    }
    std::shared_ptr<const std::string> jpeg;
    try {
      jpeg = Jpeg(frames_.latest(), mask);
    } catch (const std::exception& e) {
      SendError(res, 502, e.what());
      return;
    }
    if (jpeg == nullptr) {
      SendError(res, 404, "no camera frame has arrived yet");
      return;
    }
    res.set_header("Cache-Control", "no-store");
    res.set_content(*jpeg, "image/jpeg");
  });

  s.Get("/api/stream.mjpg", [this](const httplib::Request& req, httplib::Response& res) {
    const bool mask = req.get_param_value("mask") == "1";
    if (mask && !mask_) {
      SendError(res, 404, "the red-mask view is not available in this client");
      return;
    }
    res.set_header("Cache-Control", "no-store");
    auto guard = std::make_shared<StreamGuard>(open_streams_);
    auto last_seq = std::make_shared<std::uint64_t>(0);
    auto last_sent = std::make_shared<std::chrono::steady_clock::time_point>();
    const auto min_gap = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / config_.max_stream_fps));
    res.set_chunked_content_provider(
        std::string("multipart/x-mixed-replace; boundary=") + kBoundary,
        [this, mask, guard, last_seq, last_sent, min_gap](std::size_t, httplib::DataSink& sink) {
          if (stopping_.load()) return false;
          const auto wait_until = *last_sent + min_gap;
          if (std::chrono::steady_clock::now() < wait_until)
            std::this_thread::sleep_until(wait_until);
          auto frame = frames_.WaitForNewer(*last_seq, std::chrono::milliseconds(500));
          if (stopping_.load()) return false;
          if (frame == nullptr) return sink.is_writable();
          std::shared_ptr<const std::string> jpeg;
          try {
            jpeg = Jpeg(frame, mask);
          } catch (const std::exception& e) {
            NAOXCS_LOG(kWarn, "console: cannot show frame " << frame->seq << ": " << e.what());
            *last_seq = frame->seq;
            return true;
          }
          std::ostringstream head;
          head << "--" << kBoundary
               << "\r\nContent-Type: image/jpeg\r\nContent-Length: " << jpeg->size()
               << "\r\nX-Frame-Seq: " << frame->seq << "\r\n\r\n";
          const std::string h = head.str();
          *last_seq = frame->seq;
          *last_sent = std::chrono::steady_clock::now();
          return sink.write(h.data(), h.size()) && sink.write(jpeg->data(), jpeg->size()) &&
                 sink.write("\r\n", 2);
        });
  });

  s.Get("/api/events", [this](const httplib::Request& req, httplib::Response& res) {
    // A viewer that fetched /api/trials first asks only for the trials after those.
    std::uint32_t since = 0;
    if (req.has_param("since")) {
      try {
        since = static_cast<std::uint32_t>(std::stoul(req.get_param_value("since")));
      } catch (const std::exception&) {
        SendError(res, 400, "since must be a trial number");
        return;
      }
    }
    res.set_header("Cache-Control", "no-store");
    auto guard = std::make_shared<StreamGuard>(open_streams_);
    auto seen = std::make_shared<std::uint64_t>(0);
    auto trials_sent = std::make_shared<std::uint32_t>(since);
    auto last_sent = std::make_shared<std::chrono::steady_clock::time_point>();
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, guard, seen, trials_sent, last_sent](std::size_t, httplib::DataSink& sink) {
          if (stopping_.load()) return false;
          // At most ten states a second: a fast sim steps thousands of times a second.
          const auto wait_until = *last_sent + kEventInterval;
          if (std::chrono::steady_clock::now() < wait_until)
            std::this_thread::sleep_until(wait_until);
          const std::uint64_t now_version = session_.WaitForChange(
              *seen, std::chrono::duration_cast<std::chrono::milliseconds>(kEventHeartbeat));
          if (stopping_.load()) return false;
          std::string out;
          const json trials = session_.Trials(*trials_sent);
          for (const json& t : trials) {
            out += "event: trial\ndata: " + t.dump() + "\n\n";
            *trials_sent = t["trial"].get<std::uint32_t>();
          }
          out += "event: state\ndata: " + session_.State().dump() + "\n\n";
          *seen = now_version;
          *last_sent = std::chrono::steady_clock::now();
          return sink.write(out.data(), out.size());
        });
  });
}

}  // namespace naoxcs::console
