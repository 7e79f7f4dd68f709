"""What the bilateral benchmarks over the stations share: the options of their runs, and what they
write when they are done: the results as JSON (with the command that produced them), the markdown
table to a file and to stdout."""
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))


def add_run_arguments(parser):
    """The options every such benchmark takes: where its runs go, on which domain, with which
    executables, and where its results go."""
    parser.add_argument("--out", required=True, help="folder for the runs (one sub-folder each)")
    parser.add_argument("--domain-id", type=int, default=224, help="DDS domain of the runs (default 224)")
    parser.add_argument("--bin-dir", default=os.path.join(ROOT, "build", "bin"), help="the stations' executables")
    parser.add_argument("--json", help="write the results as JSON")
    parser.add_argument("--markdown", help="write the results as a markdown table")


def markdown_table(columns, results):
    """The lines of a markdown table, a row per result. columns: (header, cell) pairs, cell a
    str.format template over a result's keys or a function of the result."""
    def cell_text(cell, result):
        return cell(result) if callable(cell) else cell.format(**result)

    lines = ["| " + " | ".join(header for header, _ in columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(cell_text(cell, r) for _, cell in columns) + " |" for r in results]
    return lines


def write_results(results, columns, json_path=None, markdown_path=None):
    """The results as JSON to json_path, and as a markdown table (markdown_table(columns, ...)) to
    markdown_path and to stdout."""
    if json_path:
        with open(json_path, "w") as f:
            json.dump({"command": " ".join(sys.argv), "runs": results}, f, indent=2)
    text = "\n".join(markdown_table(columns, results)) + "\n"
    if markdown_path:
        with open(markdown_path, "w") as f:
            f.write(text)
    print(text)
