"""The chapter 6 figures of one recording, one file each (matplotlib, Agg backend: no display)."""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

AXES = ["X", "Y", "Z"]
PLANES = [(0, 1), (0, 2), (1, 2)]  # X-Y (top view), X-Z (side), Y-Z (front)


class FigureWriter:
    def __init__(self, analysis, out_dir, fmt, progress=None):
        self.a = analysis
        self.out_dir = out_dir
        self.fmt = fmt
        self.progress = progress
        self.written = []

    # --- helpers
    def _figure(self, rows, cols, what, size=(9, 7)):
        fig, axes = plt.subplots(rows, cols, figsize=size, squeeze=False)
        fig.suptitle(f"{self.a.run.title()}\n{what}", fontsize=11)
        return fig, axes

    def _save(self, fig, name):
        fig.tight_layout()
        path = os.path.join(self.out_dir, f"{name}.{self.fmt}")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        self.written.append(os.path.basename(path))
        if self.progress:
            self.progress(f"wrote {path}")

    def _marks(self, ax):
        """Engage time and run.json events as vertical lines on a time axis."""
        run = self.a.run
        if run.engage_ns is not None:
            ax.axvline(self.a.seconds([run.engage_ns])[0], color="0.5", ls=":", lw=1)
        for t_ns, _label in run.events:
            ax.axvline(self.a.seconds([t_ns])[0], color="tab:purple", ls=":", lw=0.8)

    def _per_axis(self, what, curves, ylabel, name, norm=None):
        """Three stacked axes (X, Y, Z) of time series; curves = [(t, (n, 3), label, style)]."""
        rows = 4 if norm is not None else 3
        fig, axes = self._figure(rows, 1, what, size=(9, 2.2 * rows + 1))
        for i in range(3):
            ax = axes[i][0]
            for t, values, label, style in curves:
                ax.plot(t, values[:, i], style, label=label, lw=1.2, ms=2)
            ax.set_ylabel(f"{AXES[i]} {ylabel}")
            ax.grid(True, alpha=0.3)
            self._marks(ax)
        if norm is not None:
            ax = axes[3][0]
            for t, values, label, style in norm:
                ax.plot(t, values, style, label=label, lw=1.2)
            ax.set_ylabel(f"|error| {ylabel}")
            ax.grid(True, alpha=0.3)
            self._marks(ax)
        axes[0][0].legend(loc="best", fontsize=8)
        axes[-1][0].set_xlabel("time since the first master sample [s]")
        self._save(fig, name)

    def _paths(self, what, curves, name):
        """Planar views of 3-D paths; curves = [((n, 3), label, style)]."""
        fig, axes = self._figure(1, 3, what, size=(13, 4.8))
        for (i, j), ax in zip(PLANES, axes[0]):
            for points, label, style in curves:
                if len(points):
                    ax.plot(points[:, i], points[:, j], style, label=label, lw=1.2, ms=2)
            ax.set_xlabel(f"{AXES[i]} [m]")
            ax.set_ylabel(f"{AXES[j]} [m]")
            ax.set_aspect("equal", adjustable="datalim")
            ax.grid(True, alpha=0.3)
        axes[0][0].legend(loc="best", fontsize=8)
        self._save(fig, name)

    # --- the figures
    def master(self):
        s = self.a.series.get("master_desired")
        if s is not None and len(s["t_s"]):
            self._per_axis("master (WAM) EE: desired vs actual, WAM base frame",
                           [(s["t_s"], s["desired"], "desired", "-"),
                            (s["t_s"], s["actual"], "actual (IK)", "--")],
                           "[m]", "master_trajectory")
            self._paths("master (WAM) EE path: desired vs actual, WAM base frame",
                        [(s["desired"], "desired", "-"), (s["actual"], "actual (IK)", "--")],
                        "master_path")
            error_mm = s["error"] * 1e3
            self._per_axis("master (WAM) EE position error (actual - desired)",
                           [(s["t_s"], error_mm, "error", "-")], "[mm]", "master_error",
                           norm=[(s["t_s"], np.linalg.norm(error_mm, axis=1), "|error|", "-")])
            return
        master_ee = self.a.recording.table("master_ee.csv")
        if len(master_ee):
            order = np.argsort(master_ee["t_ns"], kind="stable")
            positions = master_ee.stack(["x", "y", "z"])[order]
            t = self.a.seconds(master_ee["t_ns"][order])
            self._per_axis("master (WAM) EE from its joint states (no desired trajectory recorded)",
                           [(t, positions, "actual (FK)", "-")], "[m]", "master_trajectory")
            self._paths("master (WAM) EE path (no desired trajectory recorded)",
                        [(positions, "actual (FK)", "-")], "master_path")

    def slave(self):
        s = self.a.series["slave"]
        c = self.a.series["commands"]
        if len(s["t_s"]) == 0 and len(c["t_s"]) == 0:
            return
        engaged = c["engaged"].astype(bool)
        self._per_axis("slave (Titan) EE: commanded vs actual, Titan base frame",
                       [(c["t_s"][engaged], c["target"][engaged], "commanded (engaged)", "-"),
                        (s["t_s"], s["actual_all"], "actual", "--")],
                       "[m]", "slave_trajectory")
        mapped = [(seg["mapped_path"], "mapped master path (C R dp)" if k == 0 else None, "k:")
                  for k, seg in enumerate(self.a.series["mapping"])]
        self._paths("slave (Titan) EE path: commanded, actual, mapped master path",
                    [(c["target"][engaged], "commanded", "-"),
                     (s["actual_all"], "actual", "--")] + mapped, "slave_path")
        if len(s["matched_t_s"]):
            error_mm = s["error"] * 1e3
            self._per_axis("slave (Titan) EE tracking error (actual - target of the command "
                           "followed)", [(s["matched_t_s"], error_mm, "error", "-")], "[mm]",
                           "slave_error",
                           norm=[(s["matched_t_s"], np.linalg.norm(error_mm, axis=1),
                                  "|error|", "-")])

    def mapping(self):
        segments = self.a.series["mapping"]
        if not segments:
            return
        fig, axes = self._figure(1, 1, "mapping path error: slave EE displacement vs "
                                 "C * S_R_M * master EE displacement", size=(9, 4.5))
        ax = axes[0][0]
        for k, seg in enumerate(segments):
            ax.plot(seg["t_s"], seg["error"] * 1e3, "-", color="tab:blue", lw=1.2,
                    label="at matching source times" if k == 0 else None)
            ax.plot(seg["t_s"], seg["lag_free"] * 1e3, "-", color="tab:orange", lw=1.2,
                    label="distance to the mapped master path (lag-free)" if k == 0 else None)
        ax.set_xlabel("time since the first master sample [s]")
        ax.set_ylabel("error [mm]")
        ax.grid(True, alpha=0.3)
        self._marks(ax)
        ax.legend(loc="best", fontsize=8)
        self._save(fig, "mapping_error")

    def constraint(self):
        series = self.a.series["constraints"]
        active = self.a.summary["constraints"]["active"]
        names = [active] if active in series else list(series)
        if not names:
            return
        what = {"joint_volume": "joint four distance from its JVLC centre (cf. Fig 6.19, 6.23)",
                "obstacle": "obstacle point distance from the obstacle centre (cf. Fig 6.10, 6.13)",
                "joint_limit": "constrained joint angle (cf. Fig 6.4)"}
        title = what[names[0]] if len(names) == 1 else "constraint quantities (no active constraint)"
        fig, axes = self._figure(len(names), 1, title, size=(9, 3.2 * len(names) + 1))
        for ax, name in zip(axes[:, 0], names):
            s = series[name]
            scale, unit = (180.0 / math.pi, "deg") if s["unit"] == "rad" else (1.0, "m")
            ax.plot(s["t_s"], s["values"] * scale, "-", lw=1.2, label=f"{s['label']} ({s['source']})")
            threshold = s["threshold"] * scale
            kind = "limit" if name == "joint_limit" else "radius"
            ax.axhline(threshold, color="tab:red", ls="--", lw=1,
                       label=f"threshold {kind} {threshold:.4g} {unit}")
            ax.set_ylabel(f"[{unit}]")
            ax.grid(True, alpha=0.3)
            ax.legend(loc="best", fontsize=8)
            self._marks(ax)
        axes[-1][0].set_xlabel("time since the first master sample [s]")
        self._save(fig, "constraint")

    def latency(self):
        e2e_ms = self.a.series["latency_ms"]
        if len(e2e_ms) == 0:
            return
        lat = self.a.summary["latency"]
        fig, axes = self._figure(1, 1, "end-to-end latency: master sample to slave command applied",
                                 size=(9, 4.5))
        ax = axes[0][0]
        ax.hist(e2e_ms, bins=min(80, max(10, int(math.sqrt(len(e2e_ms))))), color="tab:blue",
                alpha=0.8)
        for key, style in (("p50_ms", "--"), ("p99_ms", ":")):
            ax.axvline(lat[key], color="tab:red", ls=style, label=f"{key[:3]} {lat[key]:.3f} ms")
        ax.axvline(lat["max_ms"], color="k", ls="-.", lw=0.8, label=f"max {lat['max_ms']:.3f} ms")
        ax.set_xlabel("e2e latency [ms]")
        ax.set_ylabel("samples")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
        self._save(fig, "latency")

    def write_all(self):
        for step in (self.master, self.slave, self.mapping, self.constraint, self.latency):
            step()
        return self.written
