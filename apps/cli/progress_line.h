#pragma once
// The one progress line of `run` and `bench`, on stderr: redrawn in place on a terminal (each new text
// overwrites the last, padded so that no tail of a longer one stays), one line per update otherwise,
// so that logs stay readable. Callers decide how often to update.

#include <cstddef>
#include <string>

namespace si::cli {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  [[nodiscard]] bool enabled() const { return enabled_; }
  // On a terminal, is this stderr (updates may then be frequent)?
  [[nodiscard]] bool tty() const { return tty_; }
  void Update(const std::string& text);
  // Ends the line on a terminal (a no-op in logs, where every update ended its own).
  void Done();

 private:
  bool enabled_;
  bool tty_;
  std::size_t last_length_ = 0;
  bool open_ = false;
};

}  // namespace si::cli
