// The ROS 2 mirror's byte check (docs/ros2.md, tests/ros2/test_ros2_mirror.py): every payload a
// ROS-2-style subscriber received (one JSON line each: topic, type, cdr as hex, the subscriber's
// own decoding as value) is decoded with a ROS 2 serializer (@foxglove/rosmsg2-serialization)
// from the message definitions of ros2/common_interfaces, compared with the subscriber's
// decoding, and encoded again, which must give the received bytes exactly: the encoding, then
// the 0-3 zero bytes that pad an RTPS DATA submessage to 4 bytes (a receiver cannot tell them
// from the payload: ROS 2 nodes receive them too) and nothing else.
//   node ros2_cdr_check.cjs SAMPLES.jsonl   -> one JSON summary line; exit 0 all equal, 1 not, 2 bad input
import { readFile } from "node:fs/promises";

import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";

import { DEFINITIONS, parsedDefinitions } from "./ros2_messages.mjs";

/** Plain JSON values of a decoded message: typed arrays as arrays, bigint as number. */
function plain(value) {
  if (ArrayBuffer.isView(value)) return Array.from(value, plain);
  if (Array.isArray(value)) return value.map(plain);
  if (typeof value === "bigint") return Number(value);
  if (value && typeof value === "object") return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, plain(v)]));
  return value;
}

/** The first path where a and b differ, or null. */
function difference(a, b, path = "") {
  if (typeof a !== typeof b) return `${path}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`;
  if (a && typeof a === "object") {
    const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
    if (Array.isArray(a) !== Array.isArray(b)) return `${path}: array vs object`;
    for (const k of keys) {
      if (!(k in a) || !(k in b)) return `${path}.${k}: present on one side only`;
      const d = difference(a[k], b[k], `${path}.${k}`);
      if (d) return d;
    }
    return null;
  }
  return a === b ? null : `${path}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`;
}

async function main() {
  const file = process.argv[2];
  if (!file || process.argv.length > 3) {
    console.error("usage: node ros2_cdr_check.cjs SAMPLES.jsonl");
    process.exit(2);
  }
  const lines = (await readFile(file, "utf8")).split("\n").filter((l) => l.trim() !== "");
  const codecs = new Map();
  const byTopic = {};
  const failures = [];
  let checked = 0;
  const padding = {};  // alignment bytes after the encoding: count of samples
  for (const [index, line] of lines.entries()) {
    const where = `${file}:${index + 1}`;
    let sample;
    try {
      sample = JSON.parse(line);
    } catch (e) {
      console.error(`${where}: not JSON: ${e.message}`);
      process.exit(2);
    }
    if (!(sample.type in DEFINITIONS)) {
      console.error(`${where}: type ${sample.type} has no ROS 2 definition here`);
      process.exit(2);
    }
    if (!codecs.has(sample.type)) {
      const definitions = parsedDefinitions(sample.type);
      codecs.set(sample.type, { reader: new MessageReader(definitions), writer: new MessageWriter(definitions) });
    }
    const { reader, writer } = codecs.get(sample.type);
    const bytes = Buffer.from(sample.cdr, "hex");
    const fail = (why) => failures.length < 20 && failures.push(`${where} (${sample.topic}): ${why}`);
    checked += 1;
    byTopic[sample.topic] = (byTopic[sample.topic] ?? 0) + 1;
    let decoded;
    try {
      decoded = reader.readMessage(bytes);
    } catch (e) {
      fail(`the ROS 2 serializer cannot decode it: ${e.message}`);
      continue;
    }
    const d = difference(plain(decoded), sample.value, "value");
    if (d) fail(`the ROS 2 serializer and the subscriber decode it differently: ${d}`);
    const again = Buffer.from(writer.writeMessage(decoded));
    const tail = bytes.subarray(again.length);
    const aligned = tail.length < 4 && bytes.length % 4 === 0 && tail.every((b) => b === 0);
    if (!bytes.subarray(0, again.length).equals(again) || !aligned) {
      let at = 0;
      while (at < Math.min(again.length, bytes.length) && again[at] === bytes[at]) at += 1;
      fail(`re-encoded ${again.length} bytes differ from the ${bytes.length} received (beyond the RTPS alignment), first at byte ${at}`);
    }
    padding[tail.length] = (padding[tail.length] ?? 0) + 1;
  }
  console.log(JSON.stringify({ checked, by_topic: byTopic, alignment_bytes: padding, failures }));
  process.exit(failures.length === 0 && checked > 0 ? 0 : 1);
}

main().catch((e) => {
  console.error(`ros2_cdr_check: ${e.stack ?? e}`);
  process.exit(2);
});
