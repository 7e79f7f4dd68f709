/* An example slave driver plugin, written in C and built outside the project's source tree
 * against the installed SDK (find_package(teleop) or pkg-config teleop-driver): docs/drivers.md.
 *
 * "example_arm" is an arm that moves each joint toward its set-point at no more than a fraction
 * of its velocity limit, as a real servo would; a real driver would talk to the arm's controller
 * in configure (open), activate (servo on), read (encoders) and write (set-points).
 * Params: speed_fraction (0 < f <= 1, default 1). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime under a strict -std=c11 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <teleop/driver/driver_api.h>

typedef struct {
  uint32_t n;
  double q[TELEOP_DRIVER_MAX_JOINTS];
  double qdot[TELEOP_DRIVER_MAX_JOINTS];
  double vmax[TELEOP_DRIVER_MAX_JOINTS];
  double speed_fraction;
  char speed_text[64];
} example_arm;

static int64_t now_ns(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

static teleop_driver* create(const teleop_driver_config* config, char* error) {
  example_arm* arm = calloc(1, sizeof *arm);
  if (arm == NULL) {
    snprintf(error, TELEOP_DRIVER_ERROR_SIZE, "out of memory");
    return NULL;
  }
  arm->n = config->joint_count;
  for (uint32_t j = 0; j < arm->n; ++j) {
    arm->q[j] = config->initial_position[j];
    arm->vmax[j] = config->velocity_max[j];
  }
  arm->speed_fraction = 1.0;
  for (uint32_t i = 0; i < config->param_count; ++i) {
    if (strcmp(config->param_keys[i], "speed_fraction") == 0) {
      snprintf(arm->speed_text, sizeof arm->speed_text, "%s", config->param_values[i]);
    } else {
      snprintf(error, TELEOP_DRIVER_ERROR_SIZE, "unknown param %s (speed_fraction)", config->param_keys[i]);
      free(arm);
      return NULL;
    }
  }
  return (teleop_driver*)arm;
}

static teleop_driver_result configure(teleop_driver* self, char* error) {
  example_arm* arm = (example_arm*)self;
  if (arm->speed_text[0] != '\0') {
    char* end = NULL;
    arm->speed_fraction = strtod(arm->speed_text, &end);
    if (end == arm->speed_text || *end != '\0' || !(arm->speed_fraction > 0.0 && arm->speed_fraction <= 1.0)) {
      snprintf(error, TELEOP_DRIVER_ERROR_SIZE, "speed_fraction = '%s': expected a number in (0, 1]", arm->speed_text);
      return TELEOP_DRIVER_ERROR;
    }
  }
  return TELEOP_DRIVER_OK;
}

static teleop_driver_result activate(teleop_driver* self, char* error) {
  (void)self;
  (void)error;
  return TELEOP_DRIVER_OK;
}

static teleop_driver_result read_state(teleop_driver* self, int64_t station_now_ns, teleop_driver_state* state,
                                       char* error) {
  example_arm* arm = (example_arm*)self;
  (void)station_now_ns; /* the arm is measured now, on CLOCK_MONOTONIC */
  (void)error;
  state->stamp_ns = now_ns();
  state->joint_count = arm->n;
  for (uint32_t j = 0; j < arm->n; ++j) {
    state->position[j] = arm->q[j];
    state->velocity[j] = arm->qdot[j];
    state->effort[j] = 0.0;
  }
  state->fault = 0;
  state->flags = 0;
  return TELEOP_DRIVER_OK;
}

static teleop_driver_result write_command(teleop_driver* self, const teleop_driver_command* command, char* error) {
  example_arm* arm = (example_arm*)self;
  if (command->joint_count != arm->n) {
    snprintf(error, TELEOP_DRIVER_ERROR_SIZE, "a set-point of %u joints for an arm of %u", command->joint_count, arm->n);
    return TELEOP_DRIVER_ERROR;
  }
  for (uint32_t j = 0; j < arm->n; ++j) {
    const double max_step = arm->speed_fraction * arm->vmax[j] * command->dt_s;
    double step = command->position[j] - arm->q[j];
    if (step > max_step) step = max_step;
    if (step < -max_step) step = -max_step;
    arm->q[j] += step;
    arm->qdot[j] = command->dt_s > 0.0 ? step / command->dt_s : 0.0;
  }
  return TELEOP_DRIVER_OK;
}

static teleop_driver_result deactivate(teleop_driver* self, char* error) {
  (void)self;
  (void)error;
  return TELEOP_DRIVER_OK;
}

static void on_error(teleop_driver* self) { (void)self; }

static void destroy(teleop_driver* self) { free(self); }

TELEOP_DRIVER_EXPORT const teleop_driver_api* teleop_driver_entry(uint32_t host_abi_version) {
  static const teleop_driver_api api = {TELEOP_DRIVER_ABI_VERSION, "example_arm", TELEOP_DRIVER_MODE_POSITION,
                                        create, configure, activate, read_state, write_command, deactivate,
                                        on_error, destroy, NULL};
  return host_abi_version == TELEOP_DRIVER_ABI_VERSION ? &api : NULL;
}
