//! The CAN bus time one control period takes, from the frames it carries and the bitrate, and
//! the refusal of a configuration whose bus time does not fit in half the period (the other
//! half is left to the adapter's USB latency, the drives' answer time and the host).

use std::time::Duration;

use super::frame::worst_case_bits;
use super::slcan::BITRATES;

/// Share of the period the bus may be busy.
pub const BUS_SHARE: f64 = 0.5;

/// Bits the bus carries per period with `nodes` drives, worst-case stuffing: per node an RPDO1
/// (4 bytes), a TPDO1 (8) and a TPDO2 (4); the SYNC (0 bytes) and the host's heartbeat (1);
/// the drives' heartbeats (1 byte each) once per `producer` period, spread over the periods.
pub fn bits_per_period(nodes: usize, period: Duration, producer: Duration) -> f64 {
    let per_node = worst_case_bits(4) + worst_case_bits(8) + worst_case_bits(4);
    let heartbeats = nodes as f64 * f64::from(worst_case_bits(1)) * period.as_secs_f64()
        / producer.as_secs_f64().max(period.as_secs_f64());
    f64::from(per_node) * nodes as f64
        + f64::from(worst_case_bits(0) + worst_case_bits(1))
        + heartbeats
}

/// The bus time per period at `bitrate` (bit/s).
pub fn bus_time(nodes: usize, period: Duration, producer: Duration, bitrate: u32) -> Duration {
    Duration::from_secs_f64(bits_per_period(nodes, period, producer) / f64::from(bitrate))
}

/// Checks that the bus time fits in [`BUS_SHARE`] of the period; the refusal says by how much
/// it does not, and which SLCAN bitrate or which period would work.
pub fn check(
    nodes: usize,
    period: Duration,
    producer: Duration,
    bitrate: u32,
) -> Result<Duration, String> {
    let time = bus_time(nodes, period, producer, bitrate);
    if time.as_secs_f64() <= BUS_SHARE * period.as_secs_f64() {
        return Ok(time);
    }
    let bits = bits_per_period(nodes, period, producer);
    let bitrate_that_fits = BITRATES
        .iter()
        .map(|(rate, _)| *rate)
        .find(|&rate| bits / f64::from(rate) <= BUS_SHARE * period.as_secs_f64());
    // The period that fits at this bitrate, rounded up to 0.1 ms.
    let period_that_fits = (time.as_secs_f64() / BUS_SHARE * 1e4).ceil() / 10.0;
    let bitrate_advice = match bitrate_that_fits {
        Some(rate) => format!("a bitrate of {rate} bit/s or more"),
        None => "more than classic CAN's 1000000 bit/s (fewer nodes per bus)".to_owned(),
    };
    Err(format!(
        "one period carries {bits:.0} bits on the CAN bus ({nodes} drives: RPDO1, TPDO1, TPDO2 \
         each, SYNC, heartbeats; worst-case bit stuffing), {:.0} us at {bitrate} bit/s, more \
         than {:.0} % of the {:.0} us period: use {bitrate_advice}, or a period of at least \
         {period_that_fits:.1} ms",
        time.as_secs_f64() * 1e6,
        BUS_SHARE * 100.0,
        period.as_secs_f64() * 1e6,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    const PERIOD: Duration = Duration::from_millis(2);
    const PRODUCER: Duration = Duration::from_millis(10);

    #[test]
    fn two_drives_fit_a_2_ms_period_at_1_mbit_but_not_at_500_kbit() {
        // 2 x (95 + 135 + 95) + 55 + 65 + 2 x 65 x 2/10 = 796 bits.
        assert!((bits_per_period(2, PERIOD, PRODUCER) - 796.0).abs() < 1e-9);
        let time = check(2, PERIOD, PRODUCER, 1_000_000).unwrap();
        assert_eq!(time.as_micros(), 796);
        let refusal = check(2, PERIOD, PRODUCER, 500_000).unwrap_err();
        assert!(
            refusal.contains("1592 us at 500000 bit/s")
                && refusal.contains("a bitrate of 800000 bit/s or more")
                && refusal.contains("a period of at least 3.2 ms"),
            "{refusal}"
        );
    }
}
