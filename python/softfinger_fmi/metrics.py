"""The metrics of a run, as src/metrics.rs defines them, from the outputs at every control
period. Kept in step with the Rust definition by the test that compares the Dask engine's rows
with `softfinger sweep`'s run by run."""

import math

SWING_WINDOW = 0.4  # s

COLUMNS = (
    "max_tracking_error",
    "rms_tracking_error",
    "swing_first",
    "swing_last",
    "growth_ratio",
    "contact_lost",
    "contact_lost_at",
    "peak_torque",
    "peak_gamma",
)


def compute(samples, t_start, t_move):
    """`samples`: dicts with time, e_o and the lists d, contact, tau, gamma. Returns a dict of
    COLUMNS (contact_lost_at None when contact was never lost)."""
    end = t_start + t_move
    tolerance = 1e-9 * t_move
    within = [s for s in samples if t_start - tolerance <= s["time"] <= end + tolerance]

    def swing(start, stop):
        window = [s for s in within if start - tolerance <= s["time"] <= stop + tolerance]
        if not window:
            return 0.0
        fingers = len(window[0]["d"])
        return max(
            max(s["d"][i] for s in window) - min(s["d"][i] for s in window) for i in range(fingers)
        )

    lost = next((s["time"] for s in within if not all(s["contact"])), None)
    swing_first = swing(t_start, t_start + SWING_WINDOW)
    swing_last = swing(end - SWING_WINDOW, end)
    squared = 0.0
    for s in within:
        squared += s["e_o"] * s["e_o"]
    return {
        "max_tracking_error": max((abs(s["e_o"]) for s in within), default=0.0),
        "rms_tracking_error": math.sqrt(squared / max(len(within), 1)),
        "swing_first": swing_first,
        "swing_last": swing_last,
        "growth_ratio": (
            swing_last / swing_first if swing_first else (math.inf if swing_last else math.nan)
        ),
        "contact_lost": 1.0 if lost is not None else 0.0,
        "contact_lost_at": lost,
        "peak_torque": max((abs(v) for s in within for v in s["tau"]), default=0.0),
        "peak_gamma": max((abs(v) for s in within for v in s["gamma"]), default=0.0),
    }
