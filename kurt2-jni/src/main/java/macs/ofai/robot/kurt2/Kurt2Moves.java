package macs.ofai.robot.kurt2;

import java.util.Locale;

/**
 * Closed-loop moves on the driver's odometry: straight lines to a goal point and turns on the spot
 * to a goal heading, each commanded every 20 ms (well inside the 0.6 s command timeout) with a
 * slow-down near the goal. A move ends when the base has come to rest within tolerance of its goal;
 * an overshoot (a late stop on a slow host) is driven back. Goals are absolute, so errors of one
 * move do not carry into the next: {@link #square(double)} closes on its start.
 */
public final class Kurt2Moves {
    /** Distance tolerance, metres. */
    public static final double DISTANCE_TOLERANCE = 0.004;
    /** Heading tolerance, radians. */
    public static final double ANGLE_TOLERANCE = 0.004;

    private final Kurt2 base;
    private final double speed;
    private final double turnRate;

    /** Moves at {@code speed} m/s and turns with ω up to {@code turnRate} rad/s (wheels at ∓axis·ω). */
    public Kurt2Moves(Kurt2 base, double speed, double turnRate) {
        if (!(speed > 0) || !(turnRate > 0)) {
            throw new IllegalArgumentException("speed and turn rate must be positive: " + speed + ", " + turnRate);
        }
        this.base = base;
        this.speed = speed;
        this.turnRate = turnRate;
    }

    /**
     * Drives {@code metres} forward (negative: backward) along the current heading.
     *
     * @throws IllegalStateException when the driver faults or the move does not finish in time
     */
    public void straight(double metres) throws InterruptedException {
        Odometry.Pose p = base.pose();
        driveTo(p.x() + metres * StrictMath.cos(p.theta()), p.y() + metres * StrictMath.sin(p.theta()), p.theta());
    }

    /** Turns by {@code radians} on the spot (positive: counter-clockwise). */
    public void turn(double radians) throws InterruptedException {
        turnTo(base.pose().theta() + radians);
    }

    /** A square of side {@code side} metres from the current pose, turning left at each corner. */
    public void square(double side) throws InterruptedException {
        Odometry.Pose s = base.pose();
        double x = s.x();
        double y = s.y();
        double h = s.theta();
        for (int i = 0; i < 4; i++) {
            x += side * StrictMath.cos(h);
            y += side * StrictMath.sin(h);
            driveTo(x, y, h);
            h += Math.PI / 2;
            turnTo(h);
        }
    }

    /** Drives along heading {@code heading} until the point (gx, gy) is reached and the base is at rest. */
    private void driveTo(double gx, double gy, double heading) throws InterruptedException {
        double cos = StrictMath.cos(heading);
        double sin = StrictMath.sin(heading);
        Odometry.Pose p0 = base.pose();
        long deadline = deadline(StrictMath.hypot(gx - p0.x(), gy - p0.y()) / speed);
        while (true) {
            Odometry.Pose p = base.pose();
            double along = (gx - p.x()) * cos + (gy - p.y()) * sin;
            if (Math.abs(along) <= DISTANCE_TOLERANCE && atRest()) {
                break;
            }
            check(deadline, "drive to " + gx + ", " + gy);
            if (Math.abs(along) <= DISTANCE_TOLERANCE) {
                base.stop();
            } else {
                double v = Math.signum(along) * Math.max(0.02, Math.min(speed, 1.2 * Math.abs(along)));
                double err = Math.IEEEremainder(heading - p.theta(), 2 * Math.PI);
                base.setVelocity(v, 0.5 * err);
            }
            Thread.sleep(20);
        }
        base.stop();
    }

    private void turnTo(double goal) throws InterruptedException {
        double rate = 2 * base.geometry().turningAdaptation() * turnRate; // setVelocity(0, ω) turns at 2·adaptation·ω
        long deadline = deadline(Math.abs(goal - base.pose().theta()) / rate);
        while (true) {
            double err = goal - base.pose().theta();
            if (Math.abs(err) <= ANGLE_TOLERANCE && atRest()) {
                break;
            }
            check(deadline, "turn to " + goal);
            if (Math.abs(err) <= ANGLE_TOLERANCE) {
                base.stop();
            } else {
                base.setVelocity(0, Math.signum(err) * Math.max(0.03, Math.min(turnRate, 1.5 * Math.abs(err))));
            }
            Thread.sleep(20);
        }
        base.stop();
    }

    /** The pose did not change over 60 ms. */
    private boolean atRest() throws InterruptedException {
        Odometry.Pose a = base.pose();
        Thread.sleep(60);
        Odometry.Pose b = base.pose();
        return StrictMath.hypot(b.x() - a.x(), b.y() - a.y()) < 1e-4 && Math.abs(b.theta() - a.theta()) < 1e-4;
    }

    private long deadline(double expectedSeconds) {
        return System.nanoTime() + (long) ((expectedSeconds * 5 + 10) * 1e9);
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
