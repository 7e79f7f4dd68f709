// Bundles teleop-mcap (teleop_mcap.mjs with @mcap/core, @foxglove/rosmsg2-serialization, yaml)
// and the ROS 2 byte check (ros2_cdr_check.mjs, the ROS 2 mirror's test) into one CommonJS file
// each for node (their CommonJS dependencies require node built-ins): node build.mjs OUT_DIR.
// Run by the CMake target teleop-mcap after npm ci; no network at run time.
import { build } from "esbuild";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) {
  console.error("usage: node build.mjs OUT_DIR");
  process.exit(2);
}
await build({
  entryPoints: [join(here, "teleop_mcap.mjs"), join(here, "ros2_cdr_check.mjs")],
  bundle: true,
  platform: "node",
  format: "cjs",
  target: "node18",
  outdir: out,
  outExtension: { ".js": ".cjs" },
  logLevel: "warning",
});
