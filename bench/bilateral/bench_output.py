"""What the bilateral benchmarks write when they are done: the results as JSON (with the command
that produced them), the markdown table to a file and to stdout."""
import json
import sys


def write_results(results, table_lines, json_path=None, markdown_path=None):
    if json_path:
        with open(json_path, "w") as f:
            json.dump({"command": " ".join(sys.argv), "runs": results}, f, indent=2)
    text = "\n".join(table_lines) + "\n"
    if markdown_path:
        with open(markdown_path, "w") as f:
            f.write(text)
    print(text)
