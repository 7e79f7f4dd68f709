"""Analysis of a teleoperation run folder (docs/recordings.md) into the figures and summary of
the seed's chapter 6 (docs/report.md)."""
