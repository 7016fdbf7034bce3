/* The largest error, in ulp of the float nearest tanh(z), of the exported
   ppo_policy_tanh (the rational approximation) on every 64th float of
   [-10, 10] and on every float of [7.8, 8.0] around its clamp. Includes the
   generated source to reach its static function. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ppo_policy.c"

static double error_ulps(float z) {
  const double exact = tanh((double)z);
  const float nearest = (float)exact;
  const double ulp = (double)nextafterf(fabsf(nearest), INFINITY) - fabsf(nearest);
  return fabs((double)ppo_policy_tanh(z) - exact) / ulp;
}

static double worst_between(float low, float high, unsigned step) {
  double worst = 0.0;
  float z = low;
  while (z <= high) {
    unsigned bits;
    const double e = error_ulps(z);
    if (e > worst) worst = e;
    memcpy(&bits, &z, sizeof bits);
    /* The next float up (by `step` representable values); through zero. */
    if (z < 0.0f) {
      bits = bits > 0x80000000u + step ? bits - step : 0u;
    } else {
      bits += step;
    }
    memcpy(&z, &bits, sizeof z);
  }
  return worst;
}

int main(void) {
  const double wide = worst_between(-10.0f, 10.0f, 64u);
  const double clamp = worst_between(7.8f, 8.0f, 1u);
  printf("%.3f\n", wide > clamp ? wide : clamp);
  return 0;
}
