#include "client/console/line_editor.hpp"

#include <fcntl.h>
#include <histedit.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>

#include "common/log.hpp"

namespace naoxcs::console {

namespace {

// Ctrl-], bound to StatusKey: typed by hand it refreshes the status at once. The idle refresh
// never hands the editor a key (see ReadKey), so one in a line was typed or quoted by hand.
constexpr char kStatusKey = 0x1d;
// How often the read function looks at Stop() while waiting for a key.
constexpr int kStopPollMs = 100;
constexpr int kHistorySize = 1000;

// Reads one byte from stdin; 1, 0 at end of input, -1 on error.
int ReadByte(unsigned char* byte) {
  for (;;) {
    const ssize_t n = ::read(STDIN_FILENO, byte, 1);
    if (n >= 0) return static_cast<int>(n);
    if (errno != EINTR) return -1;
  }
}

}  // namespace

LineEditor::LineEditor(std::string prompt, std::filesystem::path history_file, Hooks hooks,
                       std::chrono::milliseconds status_period)
    : prompt_(std::move(prompt)),
      history_file_(std::move(history_file)),
      hooks_(std::move(hooks)),
      status_period_(status_period) {
  el_ = el_init("naoxcs", stdin, out_, stderr);
  history_ = history_init();
  HistEvent event;
  history(history_, &event, H_SETSIZE, kHistorySize);
  history(history_, &event, H_SETUNIQUE, 1);
  if (!history_file_.empty()) history(history_, &event, H_LOAD, history_file_.c_str());
  el_set(el_, EL_CLIENTDATA, this);
  el_set(el_, EL_EDITOR, "emacs");
  el_set(el_, EL_HIST, history, history_);
  el_set(el_, EL_PROMPT, &LineEditor::Prompt);
  el_set(el_, EL_GETCFN, &LineEditor::ReadKey);
  // The wide-character call with static names: el_set() would keep wide copies of the names it
  // is given that el_end() never frees (LeakSanitizer finds them).
  el_wset(el_, EL_ADDFN, L"naoxcs-complete", L"complete the word", &LineEditor::CompleteKey);
  el_wset(el_, EL_ADDFN, L"naoxcs-status", L"refresh the status line", &LineEditor::StatusKey);
  el_wset(el_, EL_ADDFN, L"naoxcs-clear", L"clear the screen", &LineEditor::ClearKey);
  el_set(el_, EL_BIND, "^I", "naoxcs-complete", nullptr);
  el_set(el_, EL_BIND, "^]", "naoxcs-status", nullptr);
  el_set(el_, EL_BIND, "^L", "naoxcs-clear", nullptr);
  // Ctrl-R searches back through the history as the words are typed, as in a shell. libedit's
  // emacs keymap already has it; bound by name so the documented key does not rest on that.
  el_set(el_, EL_BIND, "^R", "em-inc-search-prev", nullptr);
  if (::pipe2(wake_, O_NONBLOCK | O_CLOEXEC) != 0) wake_[0] = wake_[1] = -1;
  SetLogLineSink([this](const std::string& line) { return TakeLogLine(line); });
}

LineEditor::~LineEditor() {
  SetLogLineSink(nullptr);
  for (const int fd : wake_) {
    if (fd >= 0) ::close(fd);
  }
  HistEvent event;
  if (!history_file_.empty()) history(history_, &event, H_SAVE, history_file_.c_str());
  el_end(el_);
  history_end(history_);
}

std::filesystem::path LineEditor::DefaultHistoryFile() {
  if (const char* file = std::getenv("NAOXCS_CONSOLE_HISTORY")) return file;
  if (const char* state = std::getenv("XDG_STATE_HOME"); state != nullptr && *state != '\0') {
    return std::filesystem::path(state) / "naoxcs_console_history";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return std::filesystem::path(home) / ".naoxcs_console_history";
  }
  return {};
}

std::optional<std::string> LineEditor::ReadLine() {
  if (Stopped()) return std::nullopt;
  // The terminal goes into the editor's mode before the status and the prompt are shown: el_gets
  // would switch it only at its first read, after the prompt, and keys typed in between would
  // meet the terminal's own line editing (echoed twice; a Ctrl-D there becomes a NUL byte, which
  // the editor takes as "insert the next key literally").
  el_set(el_, EL_PREP_TERM, 1);
  el_resize(el_);
  {
    std::lock_guard lock(log_mutex_);
    reading_ = true;
  }
  // Log lines written while no line was read are already on the terminal; the ones a read
  // could not draw (and those after it ended) follow the line, before the command runs.
  struct EndReading {
    LineEditor& self;
    ~EndReading() {
      std::vector<std::string> lines;
      {
        std::lock_guard lock(self.log_mutex_);
        self.reading_ = false;
        lines.swap(self.log_lines_);
      }
      for (const std::string& line : lines) std::fputs((line + "\r\n").c_str(), self.out_);
      std::fflush(self.out_);
    }
  } end_reading{*this};
  shown_status_ = hooks_.status ? hooks_.status() : std::string();
  std::fputs(StatusText().c_str(), out_);
  std::fflush(out_);
  next_status_ = std::chrono::steady_clock::now() + status_period_;
  int count = 0;
  const char* line = el_gets(el_, &count);
  if (line == nullptr || count <= 0 || Stopped()) {
    if (!Stopped()) std::fputs("\n", out_);  // Ctrl-D leaves the cursor after the prompt
    std::fflush(out_);
    return std::nullopt;
  }
  std::string text(line, static_cast<std::size_t>(count));
  std::erase(text, kStatusKey);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  // Completion leaves a space after the last word; the history keeps the line without it.
  const std::string kept = text.substr(0, text.find_last_not_of(" \t") + 1);
  if (!kept.empty()) {
    HistEvent event;
    history(history_, &event, H_ENTER, kept.c_str());
  }
  return text;
}

LineEditor& LineEditor::Of(editline* el) {
  void* self = nullptr;
  el_get(el, EL_CLIENTDATA, &self);
  return *static_cast<LineEditor*>(self);
}

char* LineEditor::Prompt(editline* el) {
  return Of(el).prompt_.data();
}

int LineEditor::Columns() {
  winsize size{};
  if (::ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  return 80;
}

std::string LineEditor::StatusText() {
  // One column short of the width, so the line never wraps and the cursor stays on it.
  const std::size_t width = static_cast<std::size_t>(Columns() - 1);
  std::string text = shown_status_;
  if (text.size() > width) text.resize(width);
  return text + "\r\n";
}

int LineEditor::ReadKey(editline* el, wchar_t* key) {
  LineEditor& self = Of(el);
  for (;;) {
    if (self.Stopped()) return 0;
    const auto now = std::chrono::steady_clock::now();
    // Keys already typed go first.
    pollfd pending{STDIN_FILENO, POLLIN, 0};
    const bool typed = ::poll(&pending, 1, 0) > 0;
    if (self.hooks_.status && !typed && now >= self.next_status_) {
      self.next_status_ = now + self.status_period_;
      // Drawn here rather than through a bound key: the editor may be waiting for a key it takes
      // literally (after Ctrl-V) or as part of a sequence, and would insert or misread it.
      if (self.hooks_.status() != self.shown_status_) self.RefreshStatus();
    }
    if (!typed) self.ShowLogLines();
    const auto until_status =
        std::chrono::duration_cast<std::chrono::milliseconds>(self.next_status_ - now).count();
    pollfd in[2] = {{STDIN_FILENO, POLLIN, 0}, {self.wake_[0], POLLIN, 0}};
    const int ready = ::poll(in, self.wake_[0] >= 0 ? 2 : 1,
                             static_cast<int>(std::clamp<long long>(until_status, 1, kStopPollMs)));
    if (ready < 0 && errno != EINTR) return -1;
    if (ready <= 0 || (in[0].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
    // One UTF-8 character: its lead byte says how many follow.
    unsigned char byte = 0;
    const int got = ReadByte(&byte);
    if (got <= 0) return got;
    int more = 0;
    wchar_t value = byte;
    if ((byte & 0xe0) == 0xc0) {
      more = 1;
      value = byte & 0x1f;
    } else if ((byte & 0xf0) == 0xe0) {
      more = 2;
      value = byte & 0x0f;
    } else if ((byte & 0xf8) == 0xf0) {
      more = 3;
      value = byte & 0x07;
    }
    for (; more > 0; --more) {
      if (ReadByte(&byte) <= 0) return -1;
      value = static_cast<wchar_t>((value << 6) | (byte & 0x3f));
    }
    *key = value;
    return 1;
  }
}

bool LineEditor::LineWraps() {
  const LineInfo* line = el_line(el_);
  const std::size_t typed = static_cast<std::size_t>(line->lastchar - line->buffer);
  return prompt_.size() + typed + 1 >= static_cast<std::size_t>(Columns());
}

void LineEditor::RedrawAbovePrompt(const std::vector<std::string>& log_lines) {
  if (hooks_.status) shown_status_ = hooks_.status();
  // Clear the prompt's row, go up to the status row and clear it, write the log lines and the
  // status there, and come back to the start of the prompt's row; the editor, told its display
  // is gone, draws the prompt and the line from there and puts the cursor back where it was in
  // the line.
  std::string out = "\r\x1b[K\x1b[A\r\x1b[K";
  for (const std::string& l : log_lines) out += l + "\r\n";
  out += StatusText();
  std::fputs(out.c_str(), out_);
  std::fflush(out_);
  el_set(el_, EL_REFRESH);
}

void LineEditor::RefreshStatus() {
  // The status sits on the row above the prompt; once the line wraps that row is further up, and
  // the refresh waits for the next prompt.
  if (!LineWraps()) RedrawAbovePrompt({});
}

bool LineEditor::TakeLogLine(const std::string& line) {
  std::lock_guard lock(log_mutex_);
  if (!reading_) return false;
  log_lines_.push_back(line);
  if (wake_[1] >= 0) {
    const char byte = 1;
    [[maybe_unused]] const ssize_t n = ::write(wake_[1], &byte, 1);  // full: a wake is pending
  }
  return true;
}

std::vector<std::string> LineEditor::PendingLogLines() {
  std::lock_guard lock(log_mutex_);
  std::vector<std::string> lines;
  lines.swap(log_lines_);
  return lines;
}

void LineEditor::ShowLogLines() {
  if (wake_[0] >= 0) {
    char drain[64];
    while (::read(wake_[0], drain, sizeof drain) > 0) {
    }
  }
  if (LineWraps()) return;  // as the status: the lines wait for the end of the line
  const std::vector<std::string> lines = PendingLogLines();
  if (!lines.empty()) RedrawAbovePrompt(lines);
}

unsigned char LineEditor::StatusKey(editline* el, int) {
  LineEditor& self = Of(el);
  if (self.hooks_.status) self.RefreshStatus();
  return CC_NORM;
}

unsigned char LineEditor::CompleteKey(editline* el, int) {
  LineEditor& self = Of(el);
  if (!self.hooks_.complete) return CC_ERROR;
  const LineInfo* line = el_line(el);
  const Completion completion = self.hooks_.complete(
      std::string(line->buffer, static_cast<std::size_t>(line->cursor - line->buffer)));
  if (!completion.insert.empty()) {
    if (el_insertstr(el, completion.insert.c_str()) != 0) return CC_ERROR;
    return CC_REFRESH;
  }
  if (completion.choices.empty()) return CC_REFRESH_BEEP;
  // The choices below the line, then the status and a fresh prompt under them.
  std::string list = "\r\n";
  for (const std::string& choice : completion.choices) list += choice + "  ";
  list.erase(list.find_last_not_of(' ') + 1);
  self.shown_status_ = self.hooks_.status ? self.hooks_.status() : std::string();
  std::fputs((list + "\r\n" + self.StatusText()).c_str(), self.out_);
  std::fflush(self.out_);
  return CC_REDISPLAY;
}

unsigned char LineEditor::ClearKey(editline* el, int) {
  LineEditor& self = Of(el);
  self.shown_status_ = self.hooks_.status ? self.hooks_.status() : std::string();
  std::fputs(("\x1b[H\x1b[2J" + self.StatusText()).c_str(), self.out_);
  std::fflush(self.out_);
  return CC_REDISPLAY;
}

}  // namespace naoxcs::console
