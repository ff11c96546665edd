package macs.ofai.robot.kurt2;

/**
 * Where the Kurt2 driver and simulator read the time: a monotonic clock for their periods and
 * timeouts (the 10 ms command period, the 0.6 s command timeout, the 5 s silence of the base) and
 * a millisecond clock for the stamps of what they record. {@link #SYSTEM} is the machine's;
 * {@link SimulatedClock} is moved by a lockstep loop ({@link Kurt2Lockstep}), so that a simulated
 * robot runs as fast as the host computes it while the driver keeps exactly its real timing rules.
 */
public interface Kurt2Clock {
    /** Monotonic nanoseconds, for periods and timeouts. */
    long nanoTime();

    /** Milliseconds for stamps (since the epoch for {@link #SYSTEM}). */
    long millis();

    /** The machine's clocks: {@link System#nanoTime()} and {@link System#currentTimeMillis()}. */
    Kurt2Clock SYSTEM = new Kurt2Clock() {
        @Override
        public long nanoTime() {
            return System.nanoTime();
        }

        @Override
        public long millis() {
            return System.currentTimeMillis();
        }

        @Override
        public String toString() {
            return "system clock";
        }
    };
}
