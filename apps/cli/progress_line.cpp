#include "progress_line.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace si::cli {

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled), tty_(isatty(fileno(stderr)) != 0) {}

void ProgressLine::Update(const std::string& text) {
  if (!enabled_) return;
  if (tty_) {
    std::string line = "\r" + text;
    if (text.size() < last_length_) line.append(last_length_ - text.size(), ' ');
    last_length_ = text.size();
    open_ = true;
    std::cerr << line;
  } else {
    std::cerr << text << "\n";
  }
  std::cerr.flush();
}

void ProgressLine::Done() {
  if (enabled_ && tty_ && open_) std::cerr << "\n";
  open_ = false;
  last_length_ = 0;
}

}  // namespace si::cli
