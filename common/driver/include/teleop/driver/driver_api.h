/* The teleop driver plugin interface, version 1 (docs/drivers.md).
 *
 * A driver plugin is a shared object that exports one C function, teleop_driver_entry(), which
 * returns a table of plain C functions. No C++ type and no exception crosses this boundary, so a
 * plugin may be built with another compiler or standard library than the station. The station
 * calls the table in the lifecycle of ros2_control's hardware components:
 *
 *   create -> configure -> activate -> { read, write } per cycle -> deactivate -> destroy
 *
 * and on_error once a read or write failed (the station then stops writing; an operator RESET
 * activates the driver again). A master arm's plugin is read only (no write); a scripted one
 * (sim, replay) learns of the operator's ENGAGE and of each published sample through on_event.
 * All calls for one instance come from one thread at a time.
 * read() and write() run once per control cycle: no allocation, no blocking longer than a
 * fraction of the cycle (the station measures them and faults on an overrun).
 *
 * The station keeps its safety rules on its side of this interface (docs/safety.md): every
 * set-point a plugin's write() receives is finite and within the robot's position, velocity and
 * acceleration limits, and nothing is written while the station is faulted.
 */
#ifndef TELEOP_DRIVER_DRIVER_API_H
#define TELEOP_DRIVER_DRIVER_API_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Raised on any change of the structs or the table below; the station refuses another. */
#define TELEOP_DRIVER_ABI_VERSION 2u
/* The most joints an arm may have through this interface. */
#define TELEOP_DRIVER_MAX_JOINTS 16u
/* Room for an error text a call writes (including its terminating 0). */
#define TELEOP_DRIVER_ERROR_SIZE 256u

/* What a call returns. */
typedef enum teleop_driver_result {
  TELEOP_DRIVER_OK = 0,
  TELEOP_DRIVER_ERROR = 1 /* the call failed; its error text says why */
} teleop_driver_result;

/* Command modes (a bit mask in teleop_driver_api.command_modes). A plugin must support the
 * position mode (a slave station writes positions). A master device that can push on the
 * operator's hand (bilateral teleoperation, docs/bilateral.md) also declares the effort mode: the
 * master station with force feedback on writes joint torques (J^T f, the reflected force) every
 * cycle, zero whenever no force may reach the operator. */
#define TELEOP_DRIVER_MODE_POSITION 1u
#define TELEOP_DRIVER_MODE_VELOCITY 2u
#define TELEOP_DRIVER_MODE_EFFORT 4u

/* What the station tells a plugin at create(): the robot file's arm and the driver's params. */
typedef struct teleop_driver_config {
  uint32_t joint_count;
  const char* const* joint_names;   /* joint_count names, as in the robot file */
  const double* initial_position;   /* [rad] the robot file's initial pose (simulations start here) */
  const double* position_min;       /* [rad] */
  const double* position_max;       /* [rad] */
  const double* velocity_max;       /* [rad/s] */
  double cycle_s;                   /* the station's control period [s] */
  uint32_t param_count;             /* the deployment's driver params, as text */
  const char* const* param_keys;
  const char* const* param_values;
} teleop_driver_config;

/* One measurement. The plugin fills every field. */
typedef struct teleop_driver_state {
  int64_t stamp_ns;                 /* CLOCK_MONOTONIC when the arm was measured; must advance */
  uint32_t joint_count;
  double position[TELEOP_DRIVER_MAX_JOINTS]; /* [rad] */
  double velocity[TELEOP_DRIVER_MAX_JOINTS]; /* [rad/s] */
  double effort[TELEOP_DRIVER_MAX_JOINTS];   /* [N m]; 0 when the arm does not measure it */
  uint32_t fault;                   /* 0: healthy; otherwise the arm's fault code (its text: error) */
  uint32_t flags;                   /* TELEOP_DRIVER_STATE_* bits */
} teleop_driver_state;

/* teleop_driver_state.flags: a scripted arm (the master's sim and replay) has played all it has. */
#define TELEOP_DRIVER_STATE_FINISHED 1u

/* on_event's events. */
#define TELEOP_DRIVER_EVENT_ENGAGE 1u    /* the operator engaged: a scripted arm starts its motion */
#define TELEOP_DRIVER_EVENT_PUBLISHED 2u /* the cycle's measurement went out: a scripted arm may
                                          * compute its next one now, outside the cycle's latency */

/* One set-point. */
typedef struct teleop_driver_command {
  uint32_t mode;                    /* TELEOP_DRIVER_MODE_POSITION or TELEOP_DRIVER_MODE_EFFORT */
  uint32_t joint_count;
  double position[TELEOP_DRIVER_MAX_JOINTS]; /* [rad], mode POSITION */
  double dt_s;                      /* the real time since the previous set-point [s] (0 first) */
  double effort[TELEOP_DRIVER_MAX_JOINTS];   /* [N m], mode EFFORT: finite, within the station's force bound */
} teleop_driver_command;

typedef struct teleop_driver teleop_driver; /* the plugin's instance, opaque to the station */

/* The table teleop_driver_entry() returns. Every `error` is a buffer of TELEOP_DRIVER_ERROR_SIZE
 * bytes the plugin may write a 0-terminated text into when it returns TELEOP_DRIVER_ERROR. */
typedef struct teleop_driver_api {
  uint32_t abi_version;             /* TELEOP_DRIVER_ABI_VERSION the plugin was built with */
  const char* name;                 /* e.g. "titan-udp" */
  uint32_t command_modes;           /* TELEOP_DRIVER_MODE_* it supports */
  /* A new instance, or NULL (with error) for a config it cannot drive. */
  teleop_driver* (*create)(const teleop_driver_config* config, char* error);
  /* Checks and takes its params, opens its connection. */
  teleop_driver_result (*configure)(teleop_driver* self, char* error);
  /* Brakes off / servo on; after it, read() gives the arm's pose, where the station starts. */
  teleop_driver_result (*activate)(teleop_driver* self, char* error);
  /* `now_ns`: the station's wall clock (CLOCK_REALTIME) of this cycle, the time its sample is
   * stamped with (a scripted arm plays its script by it). */
  teleop_driver_result (*read)(teleop_driver* self, int64_t now_ns, teleop_driver_state* state, char* error);
  teleop_driver_result (*write)(teleop_driver* self, const teleop_driver_command* command, char* error);
  /* Hold still, brakes on. */
  teleop_driver_result (*deactivate)(teleop_driver* self, char* error);
  /* A read or write failed: make the arm safe (the station writes nothing until it activates
   * the driver again). */
  void (*on_error)(teleop_driver* self);
  void (*destroy)(teleop_driver* self);
  /* Optional (NULL: nothing to do): an event of the station, `now_ns` its wall clock
   * (CLOCK_REALTIME, as its samples are stamped). */
  teleop_driver_result (*on_event)(teleop_driver* self, uint32_t event, int64_t now_ns, char* error);
} teleop_driver_api;

/* Marks the entry point exported from a plugin built with hidden visibility. */
#define TELEOP_DRIVER_EXPORT __attribute__((visibility("default")))

/* The one symbol a plugin exports. `host_abi_version` is the station's TELEOP_DRIVER_ABI_VERSION;
 * a plugin may return NULL for a version it does not serve. */
TELEOP_DRIVER_EXPORT const teleop_driver_api* teleop_driver_entry(uint32_t host_abi_version);
typedef const teleop_driver_api* (*teleop_driver_entry_fn)(uint32_t host_abi_version);

#ifdef __cplusplus
}
#endif

#endif /* TELEOP_DRIVER_DRIVER_API_H */
