package macs.ofai.robot.kurt2;

/**
 * Pose from encoder tick deltas, per ENCODER frame: wheel travel = perimeter · ticks / ticks per
 * turn; the heading changes by (L − R) / axis · turning adaptation in the public driver's clockwise
 * convention, here reported counter-clockwise (x forward, y left, θ positive to the left):
 * Δθ = (R − L) / axis · adaptation; then the robot steps (L + R) / 2 along the new heading.
 * Not thread-safe; the driver guards it.
 */
public final class Odometry {
    private final Kurt2Geometry geometry;
    private double x;
    private double y;
    private double theta;
    private double travelled;

    public Odometry(Kurt2Geometry geometry) {
        this.geometry = geometry;
    }

    /** Integrates one ENCODER frame's tick deltas. */
    public void update(int leftTicks, int rightTicks) {
        double l = geometry.distance(leftTicks);
        double r = geometry.distance(rightTicks);
        theta += geometry.headingChange(l, r);
        double step = (l + r) / 2.0;
        x += step * StrictMath.cos(theta);
        y += step * StrictMath.sin(theta);
        travelled += Math.abs(step);
    }

    /** Sets the pose. */
    public void reset(double x, double y, double theta) {
        this.x = x;
        this.y = y;
        this.theta = theta;
        this.travelled = 0;
    }

    public double x() {
        return x;
    }

    public double y() {
        return y;
    }

    /** Heading in radians, counter-clockwise, not wrapped. */
    public double theta() {
        return theta;
    }

    /** Metres travelled (sum of |step|). */
    public double travelled() {
        return travelled;
    }

    /** The pose as (x, y, θ). */
    public Pose pose() {
        return new Pose(x, y, theta);
    }

    /** A planar pose, metres and radians. */
    public record Pose(double x, double y, double theta) {
    }
}
