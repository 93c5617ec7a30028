#pragma once
// Munsell Value <-> luminance factor Y by the ASTM D1535 fifth-order polynomial (as munsell.js):
//   Y = V (1.1914 + V (-0.22533 + V (0.23352 + V (-0.020484 + V 0.00081939)))) / 100
// with Y relative to the white (the polynomial gives Y(10) = 1 to 1e-15). Y is strictly
// increasing on [0, 10].
namespace iamatree::color {

double munsell_value_to_y(double value);
// Inverse on [0, Y(10)] by safeguarded Newton iteration (|error| < 1e-12 in value); clamped.
double y_to_munsell_value(double y);
// L* of a Munsell Value: 116 f(Y) - 16 with the CIE f (cube root above (6/29)^3).
double munsell_value_to_lstar(double value);

}  // namespace iamatree::color
