#pragma once
// Numbers as text, byte for byte as printf writes them (the outputs that tests compare byte for byte
// depend on it): "%.*g" and "%.*f". std::ostream's default float format with precision(n) is "%.ng", so
// one function serves both spellings.

#include <string>

namespace common {

// printf's "%.*g": significant_digits digits, fixed or exponent form, trailing zeros dropped
// (format_g(0.1 + 0.2, 10) == "0.3"; NaN "nan" or "-nan", infinity "inf" or "-inf").
std::string format_g(double value, int significant_digits);
// Appends format_g(value, significant_digits) to out (no temporary string: the time series writer).
void append_g(std::string& out, double value, int significant_digits);

// printf's "%.*f": decimals digits after the point (format_fixed(2.345, 1) == "2.3").
std::string format_fixed(double value, int decimals);

}  // namespace common
