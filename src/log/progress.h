// The progress line of a long command on stderr (kubir run, kubir render).
#ifndef KUBIR_LOG_PROGRESS_H_
#define KUBIR_LOG_PROGRESS_H_

namespace kubir {

// Redraws the progress line in place: "\r[LABEL ][####......] NN%  DETAIL "
// with fraction in 0..1 (clamped) and DETAIL formatted printf-style; an
// empty label draws no label. Flushes stderr. The caller ends the line
// (a newline) when done.
void DrawProgress(const char* label, double fraction, const char* format, ...)
    __attribute__((format(printf, 3, 4)));

}  // namespace kubir

#endif  // KUBIR_LOG_PROGRESS_H_
