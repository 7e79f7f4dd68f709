#!/usr/bin/python3
"""teleop-report: turns a run folder of teleop-launch (docs/recordings.md) into the figures of the
seed's chapter 6 and a summary of tracking, mapping, constraint and latency figures of merit
(docs/report.md).

Exit codes: 0 success, 1 bad or missing data in the recording (or the report cannot be written),
2 bad command-line arguments (including a folder that does not exist).
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

from recording_report.csv_table import RecordingError  # noqa: E402
from recording_report.recording import load_recording  # noqa: E402

PROGRAM = "teleop-report"


def progress(message, _start=[time.monotonic()]):
    print(f"{PROGRAM}: [{time.monotonic() - _start[0]:6.2f} s] {message}", file=sys.stderr,
          flush=True)


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog=PROGRAM,
        description="Figures (chapter 6 of the seed) and summary.json / summary.md of one "
                    "recording folder written by teleop-launch.",
        epilog="Exit codes: 0 ok, 1 bad or missing data, 2 bad arguments. See docs/report.md.")
    parser.add_argument("folder", metavar="DIR", help="recording folder (teleop-launch --out DIR)")
    parser.add_argument("--out", metavar="REPORT_DIR",
                        help="where to write the report (default: DIR/report)")
    parser.add_argument("--format", choices=["png", "svg"], default="png",
                        help="figure file format (default: png)")
    parser.add_argument("--no-figures", action="store_true",
                        help="write summary.json and summary.md only")
    parser.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    args = parser.parse_args(argv)
    if not os.path.exists(args.folder):
        parser.error(f"recording folder '{args.folder}' does not exist")
    if not os.path.isdir(args.folder):
        parser.error(f"'{args.folder}' is not a folder")
    return args


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    say = (lambda _m: None) if args.quiet else progress
    folder = os.path.abspath(args.folder)
    out_dir = os.path.abspath(args.out) if args.out else os.path.join(folder, "report")
    try:
        say(f"reading {folder}")
        recording = load_recording(folder, progress=say)
        say("analysing")
        from recording_report.analysis import analyse
        analysis = analyse(recording)
        try:
            os.makedirs(out_dir, exist_ok=True)
        except OSError as err:
            raise RecordingError(f"{out_dir}: cannot create the report folder: {err}") from err
        summary = analysis.summary
        if not args.no_figures:
            say("drawing figures")
            from recording_report.figures import FigureWriter
            summary["figures"] = FigureWriter(analysis, out_dir, args.format, say).write_all()
        from recording_report.summary import write_all
        write_all(summary, out_dir)
    except RecordingError as err:
        print(f"{PROGRAM}: error: {err}", file=sys.stderr)
        return 1
    except OSError as err:
        print(f"{PROGRAM}: error: cannot write the report: {err}", file=sys.stderr)
        return 1
    for warning in summary["warnings"]:
        print(f"{PROGRAM}: warning: {warning}", file=sys.stderr)
    say(f"wrote {os.path.join(out_dir, 'summary.json')} and summary.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
