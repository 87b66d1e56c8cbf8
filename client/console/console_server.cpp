#include "client/console/console_server.hpp"

#include <httplib.h>

#include <sys/socket.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <iterator>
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
constexpr const char* kPartHead = "Content-Type: image/jpeg\r\n\r\n";
constexpr auto kEventInterval = std::chrono::milliseconds(100);
constexpr auto kEventHeartbeat = std::chrono::milliseconds(1000);

void SendJson(httplib::Response& res, const json& body, int status = 200) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(body.dump(), "application/json");
}

void SendError(httplib::Response& res, int status, const std::string& message,
               const std::string& field = {}) {
  json body = {{"error", message}, {"status", status}};
  if (!field.empty()) body["field"] = field;
  SendJson(res, body, status);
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
  const bool token_ok = std::all_of(token.begin(), token.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '-' || c == '_';
  });
  if (!token.empty() && (token.size() < 16 || token.size() > 128 || !token_ok)) {
    bad << "; token must be 16-128 letters, digits, '-' or '_'";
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
  // httplib's default sets SO_REUSEPORT, which lets a second console listen on the same port
  // and take some of the first one's requests (an emergency stop could reach the wrong one).
  // SO_REUSEADDR alone still rebinds a port in TIME_WAIT, but never shares a listening one.
  server_->set_socket_options([](int sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  Routes();
  if (config_.port == 0) {
    port_ = server_->bind_to_any_port(config_.host);
    if (port_ <= 0) throw std::runtime_error("cannot bind the console to " + config_.host);
  } else {
    if (!server_->bind_to_port(config_.host, config_.port)) {
      throw std::runtime_error("cannot bind the console to " + config_.host + ":" +
                               std::to_string(config_.port) +
                               ": the address is in use (another console, or another program, "
                               "listens there) or not this machine's; choose another --port");
    }
    port_ = config_.port;
  }
  token_ = config_.token.empty() ? RequestGuard::NewToken() : config_.token;
  guard_ = std::make_unique<RequestGuard>(config_.host, port_, token_);
  if (guard_->token_for_reads()) {
    NAOXCS_LOG(kWarn, "console: listening on " << config_.host
                                               << ", beyond loopback: anyone who can reach this "
                                                  "address and has the token can move the robot; "
                                                  "the traffic is not encrypted");
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  // httplib's stop() is lost on a server not yet listening: a Stop() right after Start() would
  // then wait for ever. Start() returns once it listens.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!server_->is_running() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  NAOXCS_LOG(kInfo, "console listening on " << url());
}

std::string ConsoleServer::url() const {
  const bool v6 = config_.host.find(':') != std::string::npos;
  std::string u = "http://" + (v6 ? "[" + config_.host + "]" : config_.host) + ":" +
                  std::to_string(port_) + "/";
  if (guard_ && guard_->token_for_reads()) u += "?token=" + token_;
  return u;
}

bool ConsoleServer::Guard(const httplib::Request& req, httplib::Response& res) const {
  GuardedRequest g;
  g.method = req.method;
  g.host = req.get_header_value("Host");
  g.origin = req.get_header_value("Origin");
  g.fetch_site = req.get_header_value("Sec-Fetch-Site");
  g.token_header = req.get_header_value("X-Naoxcs-Token");
  g.token_query = req.get_param_value("token");
  g.cookie = req.get_header_value("Cookie");
  try {
    guard_->Check(g, req.method != "GET" && req.method != "HEAD");
  } catch (const CommandError& e) {
    SendError(res, e.status(), e.what());
    return true;
  }
  if (config_.web_root.empty() || req.method != "GET" ||
      (req.path != "/" && req.path != "/index.html")) {
    return false;
  }
  // The page, with this start's token in it for its commands.
  std::ifstream in(config_.web_root / "index.html", std::ios::binary);
  std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string slot = R"(<meta name="naoxcs-token" content="">)";
  if (const std::size_t at = page.find(slot); at != std::string::npos) {
    page.replace(at, slot.size(), R"(<meta name="naoxcs-token" content=")" + token_ + R"(">)");
  }
  // The camera stream starts with the page, before its stylesheets and scripts have loaded: the
  // frame is what an operator opening the console looks for. A URL of its own for every page
  // (see streamUrl() in console.js: a browser makes a request for a URL another tab's
  // never-ending stream is fetching wait for that one to end).
  const std::string camera = R"(<img id="camera" alt="camera view">)";
  if (const std::size_t at = page.find(camera); at != std::string::npos) {
    page.replace(at, camera.size(),
                 R"(<img id="camera" alt="camera view" src="api/stream.mjpg?t=page)" +
                     std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count()) +
                     "-" + std::to_string(pages_served_.fetch_add(1) + 1) + R"(">)");
  }
  if (guard_->token_for_reads()) {
    // The page's streams and polls cannot send a header; the cookie carries the token for them.
    res.set_header("Set-Cookie", "naoxcs_token=" + token_ + "; HttpOnly; SameSite=Strict; Path=/");
  }
  res.set_header("Cache-Control", "no-store");
  res.set_content(page, "text/html; charset=utf-8");
  return true;
}

void ConsoleServer::Stop() {
  stopping_.store(true);
  if (server_) server_->stop();
  if (thread_.joinable()) thread_.join();
}

void ConsoleServer::SetFrameEncoder(std::function<std::string(const msg::CameraFrame&)> encode) {
  encode_ = std::move(encode);
}

json ConsoleServer::StateJson() {
  json s = session_.State();
  const std::shared_ptr<const msg::CameraFrame> frame = frames_.latest();
  if (frame == nullptr) {
    s["frame"] = nullptr;
    return s;
  }
  std::string bits;
  {
    std::lock_guard lock(jpeg_mutex_);
    if (bits_seq_ == frame->seq) bits = bits_;
  }
  if (bits.empty() && encode_) {
    try {
      bits = encode_(*frame);
    } catch (const std::exception& e) {
      NAOXCS_LOG(kWarn, "console: cannot encode frame " << frame->seq << ": " << e.what());
    }
    std::lock_guard lock(jpeg_mutex_);
    bits_seq_ = frame->seq;
    bits_ = bits;
  }
  const std::optional<double> age = frames_.figures().age_ms;
  s["frame"] = {{"seq", frame->seq}, {"bits", bits}, {"age_ms", age ? json(*age) : json()}};
  return s;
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

  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    return Guard(req, res) ? httplib::Server::HandlerResponse::Handled
                           : httplib::Server::HandlerResponse::Unhandled;
  });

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

  s.Get("/api/state",
        [this](const httplib::Request&, httplib::Response& res) { SendJson(res, StateJson()); });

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

  s.Get("/api/plot", [this](const httplib::Request&, httplib::Response& res) {
    SendJson(res, session_.PlotHistoryJson());
  });

  s.Get("/api/trials.csv", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_header("Content-Disposition", R"(attachment; filename="naoxcs-trials.csv")");
    res.set_content(session_.TrialsCsv(), "text/csv; charset=utf-8");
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
           try {
             // Demanding JSON keeps a page from another origin from posting a plain form here.
             const json args =
                 RequestGuard::CommandArguments(req.get_header_value("Content-Type"), req.body);
             SendJson(res, session_.Execute(req.matches[1].str(), args));
           } catch (const CommandError& e) {
             SendError(res, e.status(), e.what(), e.field());
           }
         });

  s.Get("/api/frame.jpg", [this](const httplib::Request& req, httplib::Response& res) {
    const bool mask = req.get_param_value("mask") == "1";
    if (mask && !mask_) {
      SendError(res, 404, "the red-mask view is not available in this client");
      return;
    }
    std::shared_ptr<const std::string> jpeg;
    const std::shared_ptr<const msg::CameraFrame> frame = frames_.latest();
    try {
      jpeg = Jpeg(frame, mask);
    } catch (const std::exception& e) {
      SendError(res, 502, e.what());
      return;
    }
    if (jpeg == nullptr) {
      SendError(res, 404, "no camera frame has arrived yet");
      return;
    }
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Frame-Seq", std::to_string(frame->seq));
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
    auto opened = std::make_shared<bool>(false);
    const auto min_gap = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / config_.max_stream_fps));
    res.set_chunked_content_provider(
        std::string("multipart/x-mixed-replace; boundary=") + kBoundary,
        [this, mask, guard, last_seq, last_sent, opened, min_gap](std::size_t,
                                                                  httplib::DataSink& sink) {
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
          // A browser shows a part only once what follows it arrives (Chromium: the next part's
          // headers), so each JPEG is followed at once by the boundary and the next part's
          // headers; a boundary written before each part kept the page one frame behind (and
          // black until the second frame). The next part's length is not known yet: the parts
          // carry none, the boundary ends them.
          const std::string next = std::string("--") + kBoundary + "\r\n" + kPartHead;
          const std::string h = *opened ? std::string() : next;
          const std::string end = "\r\n" + next;
          *opened = true;
          *last_seq = frame->seq;
          *last_sent = std::chrono::steady_clock::now();
          return (h.empty() || sink.write(h.data(), h.size())) &&
                 sink.write(jpeg->data(), jpeg->size()) && sink.write(end.data(), end.size());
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
    auto frame_sent = std::make_shared<std::uint64_t>(0);
    auto last_sent = std::make_shared<std::chrono::steady_clock::time_point>();
    res.set_chunked_content_provider(
        "text/event-stream", [this, guard, seen, trials_sent, frame_sent, last_sent](
                                 std::size_t, httplib::DataSink& sink) {
          if (stopping_.load()) return false;
          // At most ten states a second: a fast sim steps thousands of times a second.
          const auto wait_until = *last_sent + kEventInterval;
          if (std::chrono::steady_clock::now() < wait_until)
            std::this_thread::sleep_until(wait_until);
          // A new frame is news too (its bits are the page's overlay): wait in slices for either.
          const auto heartbeat_at = std::chrono::steady_clock::now() + kEventHeartbeat;
          std::uint64_t now_version = *seen;
          while (!stopping_.load()) {
            now_version = session_.WaitForChange(*seen, std::chrono::milliseconds(50));
            const auto frame = frames_.latest();
            const std::uint64_t frame_seq = frame ? frame->seq : 0;
            if (now_version != *seen || frame_seq != *frame_sent ||
                std::chrono::steady_clock::now() >= heartbeat_at) {
              *frame_sent = frame_seq;
              break;
            }
          }
          if (stopping_.load()) return false;
          std::string out;
          const json trials = session_.Trials(*trials_sent);
          for (const json& t : trials) {
            out += "event: trial\ndata: " + t.dump() + "\n\n";
            *trials_sent = t["trial"].get<std::uint32_t>();
          }
          out += "event: state\ndata: " + StateJson().dump() + "\n\n";
          *seen = now_version;
          *last_sent = std::chrono::steady_clock::now();
          return sink.write(out.data(), out.size());
        });
  });
}

}  // namespace naoxcs::console
