//! The emulators' clock: in real-time mode a period passes per tick of the monotonic clock,
//! and each receive waits no longer than the next tick, the next frame due out, or the poll of
//! the stop flag. The board, the Dynamixel bus and the CANopen bus all run on it.

use std::time::{Duration, Instant};

use super::{EmulatorConfig, Mode};

/// How long a receive waits at most before the stop flag is looked at again.
const STOP_POLL: Duration = Duration::from_millis(50);

/// When an emulator's next period starts (real-time mode) and how long it may wait for a frame.
#[derive(Clone, Copy, Debug)]
pub struct EmulatorClock {
    /// T_c.
    period: Duration,
    /// Whether periods pass with the clock (real-time mode) or with the host's commands.
    real_time: bool,
    /// The next period's start on the monotonic clock.
    next_tick: Instant,
}

impl EmulatorClock {
    /// The clock of `config`, its first period ending one period from now.
    pub fn new(config: &EmulatorConfig) -> EmulatorClock {
        EmulatorClock {
            period: config.period,
            real_time: config.mode == Mode::RealTime,
            next_tick: Instant::now() + config.period,
        }
    }

    /// Whether a real-time period has ended at `now`; if so the next one is scheduled. Far
    /// behind (a loaded machine) it skips ahead rather than running a burst of periods.
    pub fn tick_due(&mut self, now: Instant) -> bool {
        if !self.real_time || now < self.next_tick {
            return false;
        }
        self.next_tick += self.period;
        if self.next_tick < now {
            self.next_tick = now + self.period;
        }
        true
    }

    /// How long a receive started at `now` may wait: until the stop flag's poll, the next
    /// real-time tick, or `due` (the next frame due out), whichever comes first.
    pub fn receive_deadline(&self, now: Instant, due: Option<Instant>) -> Instant {
        let mut deadline = now + STOP_POLL;
        if self.real_time {
            deadline = deadline.min(self.next_tick);
        }
        due.map_or(deadline, |due| deadline.min(due))
    }
}

#[cfg(test)]
mod tests {
    use super::{EmulatorClock, STOP_POLL};
    use std::time::{Duration, Instant};

    fn clock(real_time: bool) -> EmulatorClock {
        EmulatorClock {
            period: Duration::from_millis(2),
            real_time,
            next_tick: Instant::now() + Duration::from_millis(2),
        }
    }

    #[test]
    fn real_time_ticks_once_per_period_and_skips_ahead_when_far_behind() {
        let mut real_time = clock(true);
        let start = real_time.next_tick;
        assert!(!real_time.tick_due(start - Duration::from_micros(1)));
        assert!(real_time.tick_due(start));
        assert_eq!(real_time.next_tick, start + Duration::from_millis(2));
        let late = start + Duration::from_millis(100);
        assert!(real_time.tick_due(late));
        assert_eq!(
            real_time.next_tick,
            late + Duration::from_millis(2),
            "no burst"
        );
        assert!(!clock(false).tick_due(late), "lockstep never ticks");
    }

    #[test]
    fn a_receive_waits_for_the_earliest_of_poll_tick_and_due_frame() {
        let now = Instant::now();
        let real_time = clock(true);
        assert_eq!(real_time.receive_deadline(now, None), real_time.next_tick);
        let soon = now + Duration::from_micros(100);
        assert_eq!(real_time.receive_deadline(now, Some(soon)), soon);
        assert_eq!(clock(false).receive_deadline(now, None), now + STOP_POLL);
    }
}
