// Deterministic elementary functions. libm's exp/log/sin/cos may differ in the last
// bit between C libraries, which would change packings across platforms; these use
// only IEEE +,-,*,/ and exact scaling (the build sets -ffp-contract=off), so the same
// seed gives the same bits everywhere. Accuracy is about 1 ulp; that is all we need.
#pragma once

namespace afpack::detmath {

double exp(double x);
double log(double x);  ///< x > 0
void sincos(double x, double& s, double& c);
double pow(double x, double y);  ///< x > 0
constexpr double pi = 3.14159265358979323846;

}  // namespace afpack::detmath
