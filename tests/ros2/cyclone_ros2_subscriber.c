/* cyclone-ros2-subscriber: a ROS-2-free stand-in for a ROS 2 node, for the ROS 2 mirror's interop
 * test (tests/ros2/test_ros2_mirror.py, docs/ros2.md). Cyclone DDS (the DDS of rmw_cyclonedds)
 * with types built by its idlc from the ROS-2-style IDL (idl/ros2/Ros2StandardMessages.idl:
 * modules pkg::msg::dds_, names ending in '_'), reliable readers as rclcpp's default QoS (keep
 * last 10; transient local for the latched topics). Every sample received is written as one JSON
 * line: its topic, type, the CDR payload as it came off the wire (hex, with its 4-byte
 * encapsulation header) and the values Cyclone decoded from it.
 *
 * usage: cyclone-ros2-subscriber --domain N --duration S --out FILE TOPIC=TYPE[:latched] ...
 *   TYPE: sensor_msgs/JointState geometry_msgs/PoseStamped geometry_msgs/TwistStamped
 *         geometry_msgs/WrenchStamped tf2_msgs/TFMessage std_msgs/String diagnostic_msgs/DiagnosticArray
 *        cyclone-ros2-subscriber --domain N --duration S --out FILE --endpoints
 *   instead: every writer and reader any participant announces on domain N (DDS discovery's
 *   DCPSPublication and DCPSSubscription), a JSON line each: kind, topic, type.
 * Stops after S seconds or at SIGINT / SIGTERM. Exit: 0 done, 1 DDS failure, 2 wrong arguments. */
#include <inttypes.h>
#include <math.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "Ros2StandardMessages.h"
#include "dds/dds.h"
#include "dds/ddsi/ddsi_serdata.h"

#define MAX_TOPICS 32
#define MAX_SAMPLES 16

typedef void (*print_fn)(FILE *out, const void *sample);

struct type_entry {
  const char *name;
  const dds_topic_descriptor_t *descriptor;
  size_t size;
  print_fn print;
};

static void print_string(FILE *out, const char *s) {
  fputc('"', out);
  for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; ++p) {
    if (*p == '"' || *p == '\\') {
      fprintf(out, "\\%c", *p);
    } else if (*p < 0x20) {
      fprintf(out, "\\u%04x", *p);
    } else {
      fputc(*p, out);
    }
  }
  fputc('"', out);
}

/* JSON has no NaN or infinity: null, which no check takes for a number. */
static void print_double(FILE *out, double v) {
  if (isfinite(v)) {
    fprintf(out, "%.17g", v);
  } else {
    fputs("null", out);
  }
}

/* A sequence as a JSON array, each element written by print_element. */
#define DEFINE_PRINT_SEQUENCE(fn, sequence_type, print_element) \
  static void fn(FILE *out, const sequence_type *seq) {         \
    fputc('[', out);                                            \
    for (uint32_t i = 0; i < seq->_length; ++i) {               \
      if (i) fputc(',', out);                                   \
      print_element(out, seq->_buffer[i]);                      \
    }                                                           \
    fputc(']', out);                                            \
  }

DEFINE_PRINT_SEQUENCE(print_doubles, dds_sequence_double, print_double)
DEFINE_PRINT_SEQUENCE(print_strings, dds_sequence_string, print_string)

static void print_header(FILE *out, const std_msgs_msg_dds__Header_ *h) {
  fprintf(out, "{\"stamp\":{\"sec\":%" PRId32 ",\"nanosec\":%" PRIu32 "},\"frame_id\":", h->stamp.sec, h->stamp.nanosec);
  print_string(out, h->frame_id);
  fputc('}', out);
}

/* ,"<key>":"<value>": a string member after an object's first. */
static void print_string_member(FILE *out, const char *key, const char *value) {
  fprintf(out, ",\"%s\":", key);
  print_string(out, value);
}

/* {"header":H,"<key>": how every stamped message starts; the caller writes the value and closes. */
static void open_stamped(FILE *out, const std_msgs_msg_dds__Header_ *h, const char *key) {
  fputs("{\"header\":", out);
  print_header(out, h);
  fprintf(out, ",\"%s\":", key);
}

/* {"x":..,"y":..,"z":..[,"w":..]}: the n components (3 or 4) of a point, vector or quaternion. */
static void print_components(FILE *out, const double *values, size_t n) {
  static const char *const kNames[] = {"x", "y", "z", "w"};
  for (size_t i = 0; i < n; ++i) {
    fprintf(out, "%s\"%s\":", i ? "," : "{", kNames[i]);
    print_double(out, values[i]);
  }
  fputc('}', out);
}

/* The components of a point or vector, and of a quaternion: print_two_parts's (values, n) pairs. */
#define XYZ(v) (const double[]){(v).x, (v).y, (v).z}, 3
#define XYZW(q) (const double[]){(q).x, (q).y, (q).z, (q).w}, 4

/* {"<first>":A,"<second>":B}: the two parts of a pose, transform, twist or wrench. */
static void print_two_parts(FILE *out, const char *first, const double *a, size_t a_n, const char *second,
                            const double *b, size_t b_n) {
  fprintf(out, "{\"%s\":", first);
  print_components(out, a, a_n);
  fprintf(out, ",\"%s\":", second);
  print_components(out, b, b_n);
  fputc('}', out);
}

static void print_joint_state(FILE *out, const void *sample) {
  const sensor_msgs_msg_dds__JointState_ *m = sample;
  open_stamped(out, &m->header, "name");
  print_strings(out, &m->name);
  fputs(",\"position\":", out);
  print_doubles(out, (const dds_sequence_double *)&m->position);
  fputs(",\"velocity\":", out);
  print_doubles(out, (const dds_sequence_double *)&m->velocity);
  fputs(",\"effort\":", out);
  print_doubles(out, (const dds_sequence_double *)&m->effort);
  fputc('}', out);
}

/* A stamped message whose body has two parts, the JSON keys its IDL field names:
 * {"header":H,"<body>":{"<first>":A,"<second>":B}}; first_parts, second_parts: XYZ or XYZW. */
#define DEFINE_PRINT_TWO_PART_STAMPED(fn, type, body, first, first_parts, second, second_parts)      \
  static void fn(FILE *out, const void *sample) {                                                    \
    const type *m = sample;                                                                          \
    open_stamped(out, &m->header, #body);                                                            \
    print_two_parts(out, #first, first_parts(m->body.first), #second, second_parts(m->body.second)); \
    fputc('}', out);                                                                                 \
  }

DEFINE_PRINT_TWO_PART_STAMPED(print_pose_stamped, geometry_msgs_msg_dds__PoseStamped_, pose, position, XYZ, orientation,
                              XYZW)
DEFINE_PRINT_TWO_PART_STAMPED(print_twist_stamped, geometry_msgs_msg_dds__TwistStamped_, twist, linear, XYZ, angular, XYZ)
DEFINE_PRINT_TWO_PART_STAMPED(print_wrench_stamped, geometry_msgs_msg_dds__WrenchStamped_, wrench, force, XYZ, torque, XYZ)

static void print_tf_message(FILE *out, const void *sample) {
  const tf2_msgs_msg_dds__TFMessage_ *m = sample;
  fputs("{\"transforms\":[", out);
  for (uint32_t i = 0; i < m->transforms._length; ++i) {
    const geometry_msgs_msg_dds__TransformStamped_ *t = &m->transforms._buffer[i];
    if (i) fputc(',', out);
    open_stamped(out, &t->header, "child_frame_id");
    print_string(out, t->child_frame_id);
    fputs(",\"transform\":", out);
    print_two_parts(out, "translation", XYZ(t->transform.translation), "rotation", XYZW(t->transform.rotation));
    fputc('}', out);
  }
  fputs("]}", out);
}

static void print_string_message(FILE *out, const void *sample) {
  const std_msgs_msg_dds__String_ *m = sample;
  fputs("{\"data\":", out);
  print_string(out, m->data);
  fputc('}', out);
}

static void print_diagnostic_array(FILE *out, const void *sample) {
  const diagnostic_msgs_msg_dds__DiagnosticArray_ *m = sample;
  open_stamped(out, &m->header, "status");
  fputc('[', out);
  for (uint32_t i = 0; i < m->status._length; ++i) {
    const diagnostic_msgs_msg_dds__DiagnosticStatus_ *s = &m->status._buffer[i];
    if (i) fputc(',', out);
    fprintf(out, "{\"level\":%u", (unsigned)s->level);
    print_string_member(out, "name", s->name);
    print_string_member(out, "message", s->message);
    print_string_member(out, "hardware_id", s->hardware_id);
    fputs(",\"values\":[", out);
    for (uint32_t k = 0; k < s->values._length; ++k) {
      if (k) fputc(',', out);
      fputs("{\"key\":", out);
      print_string(out, s->values._buffer[k].key);
      print_string_member(out, "value", s->values._buffer[k].value);
      fputc('}', out);
    }
    fputs("]}", out);
  }
  fputs("]}", out);
}

static const struct type_entry kTypes[] = {
    {"sensor_msgs/JointState", &sensor_msgs_msg_dds__JointState__desc, sizeof(sensor_msgs_msg_dds__JointState_),
     print_joint_state},
    {"geometry_msgs/PoseStamped", &geometry_msgs_msg_dds__PoseStamped__desc,
     sizeof(geometry_msgs_msg_dds__PoseStamped_), print_pose_stamped},
    {"geometry_msgs/TwistStamped", &geometry_msgs_msg_dds__TwistStamped__desc,
     sizeof(geometry_msgs_msg_dds__TwistStamped_), print_twist_stamped},
    {"geometry_msgs/WrenchStamped", &geometry_msgs_msg_dds__WrenchStamped__desc,
     sizeof(geometry_msgs_msg_dds__WrenchStamped_), print_wrench_stamped},
    {"tf2_msgs/TFMessage", &tf2_msgs_msg_dds__TFMessage__desc, sizeof(tf2_msgs_msg_dds__TFMessage_),
     print_tf_message},
    {"std_msgs/String", &std_msgs_msg_dds__String__desc, sizeof(std_msgs_msg_dds__String_), print_string_message},
    {"diagnostic_msgs/DiagnosticArray", &diagnostic_msgs_msg_dds__DiagnosticArray__desc,
     sizeof(diagnostic_msgs_msg_dds__DiagnosticArray_), print_diagnostic_array},
};

struct subscription {
  char topic[256];
  const struct type_entry *type;
  bool latched;
  dds_entity_t reader;
  unsigned long received;
};

static volatile sig_atomic_t stop_requested = 0;
static void on_signal(int signum) {
  (void)signum;
  stop_requested = 1;
}

/* Every endpoint announced on the domain, once each (a builtin-topic sample per discovery). */
static int list_endpoints(dds_entity_t participant, FILE *out, int64_t until_ns);

static int usage(const char *why) {
  fprintf(stderr,
          "cyclone-ros2-subscriber: %s\nusage: cyclone-ros2-subscriber --domain N --duration S --out FILE "
          "TOPIC=TYPE[:latched] ...\n",
          why);
  return 2;
}

static int64_t now_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (int64_t)t.tv_sec * 1000000000 + t.tv_nsec;
}

/* One sample as a JSON line: the bytes as received, and Cyclone's decoding of them. */
static bool write_sample(FILE *out, const struct subscription *sub, struct ddsi_serdata *serdata) {
  const uint32_t size = ddsi_serdata_size(serdata);
  unsigned char *bytes = malloc(size ? size : 1);
  void *sample = calloc(1, sub->type->size);
  if (!bytes || !sample) {
    free(bytes);
    free(sample);
    return false;
  }
  ddsi_serdata_to_ser(serdata, 0, size, bytes);
  const bool decoded = ddsi_serdata_to_sample(serdata, sample, NULL, NULL);
  fputs("{\"topic\":", out);
  print_string(out, sub->topic);
  print_string_member(out, "type", sub->type->name);
  fputs(",\"cdr\":\"", out);
  for (uint32_t i = 0; i < size; ++i) fprintf(out, "%02x", bytes[i]);
  fputs("\",\"value\":", out);
  if (decoded) {
    sub->type->print(out, sample);
  } else {
    fputs("null", out);
  }
  fputs("}\n", out);
  dds_sample_free(sample, sub->type->descriptor, DDS_FREE_ALL);
  free(bytes);
  return true;
}

int main(int argc, char **argv) {
  long domain = -1;
  double duration_s = -1;
  const char *out_path = NULL;
  struct subscription subs[MAX_TOPICS];
  int n = 0;
  bool endpoints = false;
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      printf("usage: cyclone-ros2-subscriber --domain N --duration S --out FILE TOPIC=TYPE[:latched] ...\n");
      return 0;
    } else if (strcmp(argv[i], "--domain") == 0 && i + 1 < argc) {
      domain = strtol(argv[++i], NULL, 10);
    } else if (strcmp(argv[i], "--duration") == 0 && i + 1 < argc) {
      duration_s = strtod(argv[++i], NULL);
    } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
      out_path = argv[++i];
    } else if (strcmp(argv[i], "--endpoints") == 0) {
      endpoints = true;
    } else if (argv[i][0] != '-' && n < MAX_TOPICS) {
      struct subscription *sub = &subs[n];
      memset(sub, 0, sizeof *sub);
      const char *eq = strchr(argv[i], '=');
      if (!eq || (size_t)(eq - argv[i]) >= sizeof sub->topic) return usage("a topic is TOPIC=TYPE[:latched]");
      memcpy(sub->topic, argv[i], (size_t)(eq - argv[i]));
      char type[128];
      snprintf(type, sizeof type, "%s", eq + 1);
      char *colon = strchr(type, ':');
      if (colon) {
        if (strcmp(colon, ":latched") != 0) return usage("the only topic option is :latched");
        *colon = '\0';
        sub->latched = true;
      }
      for (size_t t = 0; t < sizeof kTypes / sizeof kTypes[0]; ++t)
        if (strcmp(kTypes[t].name, type) == 0) sub->type = &kTypes[t];
      if (!sub->type) return usage("unknown type");
      ++n;
    } else {
      return usage("unknown argument");
    }
  }
  if (domain < 0 || domain > 232 || duration_s <= 0 || !out_path || (n == 0) == !endpoints)
    return usage("--domain 0..232, --duration > 0, --out and at least one topic (or --endpoints) are needed");
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  FILE *out = fopen(out_path, "w");
  if (!out) {
    perror(out_path);
    return 1;
  }

  const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone-ros2-subscriber: dds_create_participant: %s\n", dds_strretcode(participant));
    return 1;
  }
  if (endpoints) {
    const int status = list_endpoints(participant, out, now_ns() + (int64_t)(duration_s * 1e9));
    fclose(out);
    dds_delete(participant);
    return status;
  }
  for (int i = 0; i < n; ++i) {
    struct subscription *sub = &subs[i];
    const dds_entity_t topic = dds_create_topic(participant, sub->type->descriptor, sub->topic, NULL, NULL);
    if (topic < 0) {
      fprintf(stderr, "cyclone-ros2-subscriber: topic %s: %s\n", sub->topic, dds_strretcode(topic));
      return 1;
    }
    dds_qos_t *qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, sub->latched ? 1 : 10);
    dds_qset_durability(qos, sub->latched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    sub->reader = dds_create_reader(participant, topic, qos, NULL);
    dds_delete_qos(qos);
    if (sub->reader < 0) {
      fprintf(stderr, "cyclone-ros2-subscriber: reader %s: %s\n", sub->topic, dds_strretcode(sub->reader));
      return 1;
    }
  }

  const int64_t until = now_ns() + (int64_t)(duration_s * 1e9);
  struct ddsi_serdata *serdata[MAX_SAMPLES];
  dds_sample_info_t infos[MAX_SAMPLES];
  int status = 0;
  while (now_ns() < until && status == 0 && !stop_requested) {
    for (int i = 0; i < n && status == 0; ++i) {
      dds_return_t taken;
      while ((taken = dds_takecdr(subs[i].reader, serdata, MAX_SAMPLES, infos, DDS_ANY_STATE)) > 0) {
        for (dds_return_t k = 0; k < taken; ++k) {
          if (infos[k].valid_data) {
            if (!write_sample(out, &subs[i], serdata[k])) status = 1;
            ++subs[i].received;
          }
          ddsi_serdata_unref(serdata[k]);
        }
      }
    }
    dds_sleepfor(DDS_MSECS(2));
  }
  for (int i = 0; i < n; ++i) printf("%s %lu\n", subs[i].topic, subs[i].received);
  fclose(out);
  dds_delete(participant);
  return status;
}

static int list_endpoints(dds_entity_t participant, FILE *out, int64_t until_ns) {
  const dds_entity_t topics[2] = {DDS_BUILTIN_TOPIC_DCPSPUBLICATION, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION};
  const char *kinds[2] = {"publication", "subscription"};
  dds_entity_t readers[2];
  for (int k = 0; k < 2; ++k) {
    readers[k] = dds_create_reader(participant, topics[k], NULL, NULL);
    if (readers[k] < 0) {
      fprintf(stderr, "cyclone-ros2-subscriber: builtin reader: %s\n", dds_strretcode(readers[k]));
      return 1;
    }
  }
  void *samples[MAX_SAMPLES] = {NULL};
  dds_sample_info_t infos[MAX_SAMPLES];
  while (now_ns() < until_ns && !stop_requested) {
    for (int k = 0; k < 2; ++k) {
      const dds_return_t taken = dds_take(readers[k], samples, infos, MAX_SAMPLES, MAX_SAMPLES);
      for (dds_return_t i = 0; i < taken; ++i) {
        if (!infos[i].valid_data) continue;
        const dds_builtintopic_endpoint_t *e = samples[i];
        fprintf(out, "{\"kind\":\"%s\"", kinds[k]);
        print_string_member(out, "topic", e->topic_name);
        print_string_member(out, "type", e->type_name);
        fputs("}\n", out);
      }
      if (taken > 0) dds_return_loan(readers[k], samples, taken);
    }
    dds_sleepfor(DDS_MSECS(10));
  }
  return 0;
}
