// The shortest round-trip decimal form of a double, written byte for byte as
// std::to_chars(first, last, double) (libstdc++) writes it, in about a third
// of its instructions: the log's rows are ~270 such numbers each.
//
// The digits are Ryu's (Ulf Adams, "Ryu: fast float-to-string conversion",
// PLDI 2018: the shortest decimal inside the double's rounding interval, the
// closest of those, ties to even), which is the algorithm libstdc++ uses;
// the form is the shorter of fixed and scientific, fixed on a tie, as the
// standard asks of the plain overload. Whole numbers printed in fixed form
// (libstdc++ then prints the double's exact integer), zero, subnormals,
// infinities and NaN are left to std::to_chars itself.
// tests/log_shortest_double_test.cc compares both on millions of doubles.
#ifndef KUBIR_LOG_SHORTEST_DOUBLE_H_
#define KUBIR_LOG_SHORTEST_DOUBLE_H_

namespace kubir {

// room WriteShortest may need: "-d.ddddddddddddddddde-308" and more
constexpr int kShortestDoubleRoom = 32;

// writes v at p, which has at least kShortestDoubleRoom bytes; returns the
// end of the text (no terminating NUL)
char* WriteShortest(char* p, double v);

// builds the tables WriteShortest uses (~10^7 instructions, once per process;
// the first WriteShortest does it otherwise): LogWriter::Open calls it, so
// that it happens at set-up, not in a run's first log row
void PrepareShortest();

}  // namespace kubir

#endif  // KUBIR_LOG_SHORTEST_DOUBLE_H_
