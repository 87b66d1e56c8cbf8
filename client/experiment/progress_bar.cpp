#include "client/experiment/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <ostream>
#include <sstream>

#include "common/log.hpp"

namespace naoxcs::experiment {
namespace {

constexpr int kBarWidth = 30;
constexpr std::size_t kDetailWidth = 48;

}  // namespace

ProgressBar::ProgressBar(std::ostream& out, std::size_t total, std::string unit, bool terminal)
    : out_(out),
      total_(total),
      unit_(std::move(unit)),
      terminal_(terminal),
      log_status_(terminal && &out == &std::cerr),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  Finish();
}

bool ProgressBar::StderrIsTerminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

void ProgressBar::Update(std::size_t done, const std::string& detail) {
  const bool advanced = done != done_;
  done_ = std::min(done, total_);
  if (!terminal_) {
    if (advanced) {
      out_ << "progress: " << done_ << "/" << total_ << " " << unit_ << (detail.empty() ? "" : "  ")
           << detail << std::endl;
    }
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (!advanced && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  Draw(detail);
}

void ProgressBar::Draw(const std::string& detail) {
  const int filled = total_ == 0 ? kBarWidth : static_cast<int>(kBarWidth * done_ / total_);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kBarWidth, '.');
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char timing[64] = "";
  if (done_ > 0 && done_ < total_) {
    std::snprintf(timing, sizeof timing, "  %.0fs left",
                  elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_));
  } else {
    std::snprintf(timing, sizeof timing, "  %.0fs", elapsed);
  }
  std::string shown = detail.substr(0, kDetailWidth);
  shown.resize(kDetailWidth, ' ');
  std::ostringstream line;
  line << "[" << bar << "] " << done_ << "/" << total_ << " " << unit_ << timing << "  " << shown;
  if (log_status_) {
    SetLogStatusLine(line.str());
  } else {
    out_ << "\r" << line.str() << std::flush;
  }
}

void ProgressBar::Finish() {
  if (finished_) return;
  finished_ = true;
  if (terminal_) {
    Draw("");
    if (log_status_) {
      KeepLogStatusLine();
    } else {
      out_ << "\n" << std::flush;
    }
  }
}

}  // namespace naoxcs::experiment
