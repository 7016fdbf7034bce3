/* Feeds the exported ppo_policy_capacity_torque the rows of stdin,
   "w_in w_out r_k .. r_k+N", and prints "T_cap status" per row (T_cap as a
   hexadecimal float: exact). */
#include <stdio.h>
#include <stdlib.h>

#include "ppo_policy.h"

/* Reads the next number of the row into *value; 0 when there is none. */
static int next(char** cursor, double* value) {
  char* end;
  *value = strtod(*cursor, &end);
  if (end == *cursor) return 0;
  *cursor = end;
  return 1;
}

int main(void) {
  char line[4096];
  while (fgets(line, sizeof line, stdin)) {
    double reference[PPO_POLICY_REFERENCE_VALUES];
    double input_speed = 0.0, output_speed = 0.0;
    char* cursor = line;
    int j, ok, status = -1;
    float t_cap;
    ok = next(&cursor, &input_speed) && next(&cursor, &output_speed);
    for (j = 0; j < PPO_POLICY_REFERENCE_VALUES; ++j) ok = ok && next(&cursor, &reference[j]);
    if (!ok) {
      fprintf(stderr, "c_harness: short row: %s", line);
      return 2;
    }
    t_cap = ppo_policy_capacity_torque(input_speed, output_speed, reference, &status);
    printf("%a %d\n", (double)t_cap, status);
  }
  return 0;
}
