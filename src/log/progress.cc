#include "log/progress.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace kubir {

void DrawProgress(const char* label, double fraction, const char* format, ...) {
  constexpr int kWidth = 30;  // characters of the bar
  const double frac = std::clamp(fraction, 0.0, 1.0);
  const int fill = static_cast<int>(frac * kWidth);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < fill ? '#' : '.';
  bar[kWidth] = '\0';
  char detail[160];
  va_list args;
  va_start(args, format);
  std::vsnprintf(detail, sizeof detail, format, args);
  va_end(args);
  std::fprintf(stderr, "\r%s%s[%s] %3d%%  %s ", label, *label ? " " : "", bar,
               static_cast<int>(frac * 100), detail);
  std::fflush(stderr);
}

}  // namespace kubir
