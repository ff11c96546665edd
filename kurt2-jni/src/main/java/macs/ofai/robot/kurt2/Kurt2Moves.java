package macs.ofai.robot.kurt2;

import java.util.Locale;

/**
 * Closed-loop moves on the driver's odometry: straight lines and turns on the spot, each commanded
 * every 20 ms (well inside the 0.6 s command timeout) with a slow-down near the goal, then a stop.
 */
public final class Kurt2Moves {
    private final Kurt2 base;
    private final double speed;
    private final double turnRate;

    /** Moves at {@code speed} m/s and wheel speeds of {@code turnRate}·axis for turns. */
    public Kurt2Moves(Kurt2 base, double speed, double turnRate) {
        if (!(speed > 0) || !(turnRate > 0)) {
            throw new IllegalArgumentException("speed and turn rate must be positive: " + speed + ", " + turnRate);
        }
        this.base = base;
        this.speed = speed;
        this.turnRate = turnRate;
    }

    /**
     * Drives {@code metres} forward (negative: backward) by odometry.
     *
     * @throws IllegalStateException when the driver faults or the move does not finish in time
     */
    public void straight(double metres) throws InterruptedException {
        Odometry.Pose start = base.pose();
        double sign = Math.signum(metres);
        long deadline = deadline(Math.abs(metres) / speed);
        while (true) {
            Odometry.Pose p = base.pose();
            double done = Math.hypot(p.x() - start.x(), p.y() - start.y());
            double left = Math.abs(metres) - done;
            if (left <= 0.002) {
                break;
            }
            check(deadline, "straight " + metres + " m");
            double v = Math.max(0.03, Math.min(speed, 1.5 * left));
            // Keep the heading of the start: a small correction of ω.
            double err = Math.IEEEremainder(start.theta() - p.theta(), 2 * Math.PI);
            base.setVelocity(sign * v, 0.5 * err);
            Thread.sleep(20);
        }
        base.stop();
        Thread.sleep(100);
    }

    /** Turns by {@code radians} on the spot (positive: counter-clockwise) by odometry. */
    public void turn(double radians) throws InterruptedException {
        double goal = base.pose().theta() + radians;
        // setVelocity(0, ω) turns the base at 2 · adaptation · ω (wheels at ∓axis·ω).
        long deadline = deadline(Math.abs(radians) / (2 * base.geometry().turningAdaptation() * turnRate));
        while (true) {
            double err = goal - base.pose().theta();
            if (Math.abs(err) <= 0.003) {
                break;
            }
            check(deadline, "turn " + radians + " rad");
            double w = Math.signum(err) * Math.max(0.05, Math.min(turnRate, 2.0 * Math.abs(err)));
            base.setVelocity(0, w);
            Thread.sleep(20);
        }
        base.stop();
        Thread.sleep(100);
    }

    /** A square of side {@code side} metres, turning left at each corner. */
    public void square(double side) throws InterruptedException {
        for (int i = 0; i < 4; i++) {
            straight(side);
            turn(Math.PI / 2);
        }
    }

    private long deadline(double expectedSeconds) {
        return System.nanoTime() + (long) ((expectedSeconds * 4 + 5) * 1e9);
    }

    private void check(long deadline, String what) {
        if (base.state() != Kurt2.State.RUNNING) {
            Kurt2.Fault f = base.lastFault();
            throw new IllegalStateException(what + " aborted: driver " + base.state()
                    + (f == null ? "" : " (" + f.reason() + ")"));
        }
        if (System.nanoTime() > deadline) {
            Odometry.Pose p = base.pose();
            throw new IllegalStateException(String.format(Locale.ROOT, "%s did not finish in time (pose %.3f %.3f %.3f)",
                    what, p.x(), p.y(), p.theta()));
        }
    }
}
