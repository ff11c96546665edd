package macs.ofai.robot.kurt2;

/**
 * A clock that stands still until {@link #advance(long)} moves it: simulated time. Its stamps
 * start at a given epoch millisecond (so recorded trajectories look like the wall clock's), its
 * monotonic time at 0. Read from any thread; advanced by one.
 */
public final class SimulatedClock implements Kurt2Clock {
    private final long originMillis;
    private volatile long nanos;

    /** A clock whose stamps start at {@code originMillis}. */
    public SimulatedClock(long originMillis) {
        this.originMillis = originMillis;
    }

    /**
     * Moves the clock on by {@code millis}.
     *
     * @throws IllegalArgumentException for a negative step
     */
    public void advance(long millis) {
        if (millis < 0) {
            throw new IllegalArgumentException("a clock cannot go back " + (-millis) + " ms");
        }
        nanos += millis * 1_000_000L;
    }

    @Override
    public long nanoTime() {
        return nanos;
    }

    @Override
    public long millis() {
        return originMillis + nanos / 1_000_000L;
    }

    @Override
    public String toString() {
        return "simulated clock at " + millis() + " ms";
    }
}
