"""The wall benchmarks' figure, one for both (plot_wall.py: the loop model; plot_stations.py: the
three stations): a column per round-trip delay, the slave's position against the wall above the
force at the operator's hand, with the passivity controllers off and on."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def plot_runs(runs, out, title, position_label, force_label):
    """runs: {(delay_ms, "off" | "on"): (t [s], slave position [mm] from the wall, t [s], force [N])
    or None (a run without data: its column stays empty)}. Writes the PNG `out`; False when runs is empty."""
    delays = sorted({d for d, _ in runs})
    if not delays:
        return False
    fig, axes = plt.subplots(2, len(delays), figsize=(4 * len(delays), 6), sharex=True, squeeze=False)
    for col, delay in enumerate(delays):
        for mode, colour in (("off", "tab:red"), ("on", "tab:blue")):
            series = runs.get((delay, mode))
            if not series:
                continue
            position_t, position_mm, force_t, force_n = series
            label = f"passivity {mode}"
            axes[0][col].plot(position_t, position_mm, colour, lw=0.8, label=label)
            axes[1][col].plot(force_t, force_n, colour, lw=0.8, label=label)
        axes[0][col].axhline(0.0, color="k", lw=0.6, ls="--")
        axes[0][col].set_title(f"round trip {delay} ms")
        axes[0][col].set_ylabel(position_label)
        axes[1][col].set_ylabel(force_label)
        axes[1][col].set_xlabel("t [s]")
        axes[0][col].legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    return True
