"""The finished cases of a study folder, for the tools that tabulate them (validation_report.py,
cracking_report.py): one row per case with a metrics.json, the others named on stderr."""
import sys
from pathlib import Path


def study_and_output(argv, usage):
    """STUDY_FOLDER [OUT] from the command line (OUT defaults to docs/validation); `usage` when
    there are neither one nor two."""
    if len(argv) == 2 and argv[1] in ("-h", "--help"):
        print(usage)
        sys.exit(0)
    if len(argv) not in (2, 3):
        sys.exit(usage)
    default = Path(__file__).resolve().parent.parent / "docs" / "validation"
    return Path(argv[1]), Path(argv[2]) if len(argv) == 3 else default


def finished_rows(study, row_of):
    """row_of(case_folder) for every finished case of `study`, in case order; exits when none is."""
    study = Path(study)
    cases = sorted(p for p in (study / "cases").glob("case_*") if p.is_dir() and not p.name.endswith(".partial"))
    rows = [row_of(c) for c in cases if (c / "metrics.json").exists()]
    pending = sorted({p.name.split(".")[0] for p in (study / "cases").glob("case_*")} - {r["case"] for r in rows})
    if pending:
        print("not finished: " + ", ".join(pending), file=sys.stderr)
    if not rows:
        sys.exit(f"{study}: no finished case")
    return rows
