"""``fsmtool compare RUN_A RUN_B [...]``: simulate run folders side by side in compare.html."""

from __future__ import annotations

from pathlib import Path

from fsmtool.errors import UsageError


def add_parser(parser) -> None:
    parser.add_argument("runs", nargs="+", metavar="RUN",
                        help="run folders written by `fsmtool simulate --out DIR` (two or more)")
    parser.add_argument("--out", metavar="DIR",
                        help="output folder (default: runs/compare_<first>_<second>)")


def run(args) -> int:
    from fsmtool.analysis.folder import read_run
    from fsmtool.cli.outputs import RunFolder, default_out, manifest, write_errors
    from fsmtool.report.compare import COMPARE_FILES, EARLIER_FILES, MAX_RUNS, entries, write_compare

    if not 2 <= len(args.runs) <= MAX_RUNS:
        raise UsageError(f"compare takes 2 to {MAX_RUNS} run folders, got {len(args.runs)}")
    # every folder read and checked before anything is written; in threads, since most of a read is zlib
    # decompressing timeseries.npz, which releases the GIL (a UsageError of one is raised here as is)
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=2) as pool:
        runs = list(pool.map(read_run, args.runs))
    items = entries(runs)
    name = "compare_" + "_".join(e.figures["machine"] for e in items[:2])
    out = Path(args.out) if args.out else default_out(name)
    folder = RunFolder(out, COMPARE_FILES + EARLIER_FILES)
    try:
        with write_errors(out):
            written = write_compare(items, folder.staging)
            folder.commit(manifest("compare", name, [p.name for p in written],
                                   runs=[str(r.path) for r in runs]))
    finally:
        folder.discard()
    print(summary(items, out))
    return 0


def summary(items, out: Path) -> str:
    """One line per run and where the page is."""
    from fsmtool.cli.summary import figure
    from fsmtool.findings import printable

    lines = []
    for e in items:
        f = e.figures
        speed = figure(f["mean_speed_mps"], ".2f", " m/s")
        stride = figure(f["stride_length_m"], ".2f", " m")
        effort = figure(f["effort_per_m"], ".0f", " rad/m")
        natural = figure(f["naturalness"], ".2f")
        gps = figure(f.get("gps_sagittal_deg"), ".1f", " deg")
        fell = ", FELL" if f["fell"] else ""
        lines.append(f"  {e.label:<24} speed {speed:>9}  stride {stride:>7}  effort {effort:>9}  "
                     f"naturalness {natural}  GPS {gps}{fell}")
    lines.append(f"  page: {out / 'compare.html'}")
    return "\n".join(printable(line) for line in lines)  # labels and folders are the user's: escaped
