package macs.ofai.robot.kurt2.world;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import macs.ofai.robot.kurt2.Kurt2Geometry;

/**
 * The Kurt2 base moving in a {@link World}: the kinematic model of the simulator with contact.
 *
 * <p>Each wheel side follows its commanded speed with a bounded acceleration
 * ({@value #ACCELERATION} m/s²); the heading changes by (R − L) / axis · turning adaptation and the
 * base steps (L + R) / 2 along it (skid steer), in 1 ms sub-steps. A sub-step that would make the
 * hull overlap a wall, an obstacle or a heavy box is not taken: the base is blocked, its wheels
 * stand still (no encoder ticks) and the motor currents rise towards the stall current
 * ({@value #STALL_CURRENT_MA} mA, time constant {@value #CURRENT_TIME_CONSTANT} s) while a speed is
 * commanded. A light box in the way is pushed ahead of the hull (along the heading, just clear of
 * it; turning on the spot, the way the hull swings); where it would hit something it slides off to
 * the side, and only a box that can go nowhere (in a corner, against a crate and the hull) blocks
 * the base as well; pushing loads each
 * side with half the box's sliding friction ({@value #FRICTION} · m · g), which shows in the
 * currents ({@value #CURRENT_PER_NEWTON} mA per N, on top of {@value #IDLE_CURRENT_MA} mA plus
 * {@value #CURRENT_PER_SPEED} mA per m/s of wheel speed). A bumper (front: bit 0, back: bit 1) closes
 * when the base has been blocked moving that way and the mean current has passed
 * {@value #BUMPER_CURRENT_MA} mA (the switch needs more force than sliding a light box takes), and
 * opens when the base moves again. A turn on the spot against something fixed is blocked without
 * a bumper.
 *
 * <p>What happened is logged as {@link Event}s on the caller's clock (stalls, pushes with the
 * distance the box moved, boxes the experimenter put back), from which {@link #outcome} tells the
 * ground truth of an interval. Not thread-safe: the simulator guards it.
 */
public final class Kurt2Physics {
    /** m/s² each side may accelerate. */
    public static final double ACCELERATION = 2.0;
    /** Motor current at rest, mA. */
    public static final double IDLE_CURRENT_MA = 150;
    /** mA per m/s of the side's wheel speed. */
    public static final double CURRENT_PER_SPEED = 900;
    /** mA per newton of load on one side. */
    public static final double CURRENT_PER_NEWTON = 80;
    /** The current a blocked side rises to while a speed is commanded, mA. */
    public static final double STALL_CURRENT_MA = 3000;
    /** The motor current's time constant, s. */
    public static final double CURRENT_TIME_CONSTANT = 0.05;
    /** The mean current at which the bumper of a blocked base closes, mA. */
    public static final double BUMPER_CURRENT_MA = 1200;
    /** Sliding friction of a box on the floor. */
    public static final double FRICTION = 0.5;
    /** m/s². */
    public static final double GRAVITY = 9.81;
    /** A push that moved its box less than this (m) does not count as one in {@link #outcome}. */
    public static final double PUSH_MINIMUM = 0.02;
    /** How far an infrared ray is cast, m (the sensor reads nothing beyond). */
    public static final double INFRARED_CAST = 0.8;
    /** The angles (degrees, either way) a pushed box that hits something slides off at. */
    static final double[] SLIDE_ANGLES = {0, 30, 60, 85};
    /** How far the ultrasound rays are cast, m. */
    public static final double ULTRASOUND_CAST = 3.0;

    private static final int SUB_STEPS = 10;
    private static final double COMMANDED = 0.005;
    /** Sub-steps (ms) a stall outlasts the last blocked one. */
    private static final int STALL_HOLD = 50;
    /** A contact ends once the base has moved this far (m) or turned this much (rad) from where it was blocked. */
    private static final double CONTACT_RELEASE = 0.005;
    private static final double CONTACT_RELEASE_ANGLE = 0.02;

    /** The ground truth of an interval. */
    public enum Outcome {
        /** Nothing was touched. */
        FREE,
        /** The base stalled against something. */
        BLOCKED,
        /** A light box was pushed (at least {@value Kurt2Physics#PUSH_MINIMUM} m) and the base did not stall. */
        PUSHED
    }

    /** What an event is. */
    public enum EventKind {
        /** The base began to stall against {@code what}. */
        STALL,
        /** The base pushed box {@code what} by {@code distance} m, from {@code millis} on. */
        PUSH,
        /** The experimenter put box {@code what} back on its mark (it had moved {@code distance} m). */
        RESET
    }

    /** One event, stamped on the caller's clock. */
    public record Event(long millis, EventKind kind, String what, double distance) {
    }

    private final World world;
    private final Kurt2Geometry geometry;
    private final List<Event> events = new ArrayList<>();
    private final Map<World.Box, Push> pushes = new LinkedHashMap<>();

    /** A push going on: since when, how far the box has moved, whether it moved in this step. */
    private static final class Push {
        long startMillis = -1;
        double distance;
        boolean movedThisStep;
    }

    private double x;
    private double y;
    private double theta;
    private double targetLeft;
    private double targetRight;
    private double left;
    private double right;
    private double currentLeft = IDLE_CURRENT_MA;
    private double currentRight = IDLE_CURRENT_MA;
    private double ticksLeft;
    private double ticksRight;
    private boolean frontBlocked;
    private boolean backBlocked;
    private boolean frontBumper;
    private boolean backBumper;
    private boolean stalling;
    /** Sub-steps since the base was last blocked. */
    private int sinceBlocked = Integer.MAX_VALUE;
    /** Where the base was last blocked: the contact holds until it has moved away from there. */
    private double blockedX;
    private double blockedY;
    private double blockedTheta;
    private long steps;
    private String lastBlocker;

    /** The base at the world's start pose, at rest. */
    public Kurt2Physics(World world, Kurt2Geometry geometry) {
        this.world = world;
        this.geometry = geometry;
        this.x = world.startX();
        this.y = world.startY();
        this.theta = world.startHeading();
    }

    /** Sets the speeds the wheel sides are commanded to, m/s. */
    public void command(double leftSpeed, double rightSpeed) {
        targetLeft = leftSpeed;
        targetRight = rightSpeed;
    }

    /** Stops both sides at once (the brake). */
    public void brake() {
        targetLeft = targetRight = left = right = 0;
    }

    /** Stops the side at once (the brake of one side). */
    public void brake(boolean leftSide) {
        if (leftSide) {
            targetLeft = left = 0;
        } else {
            targetRight = right = 0;
        }
    }

    /**
     * Moves the model on by {@code dt} seconds; {@code nowMillis} stamps what happens.
     */
    public void step(double dt, long nowMillis) {
        double h = dt / SUB_STEPS;
        double a = ACCELERATION * h;
        for (int i = 0; i < SUB_STEPS; i++) {
            left += Math.max(-a, Math.min(a, targetLeft - left));
            right += Math.max(-a, Math.min(a, targetRight - right));
            subStep(h, nowMillis);
        }
        steps++;
        finishPushes(nowMillis);
        experimenter(nowMillis);
    }

    /** The most boxes one sub-step of the base pushes at once. */
    private static final int MOST_BOXES_PUSHED = 3;

    private void subStep(double h, long now) {
        double dl = left * h;
        double dr = right * h;
        double dTheta = geometry.headingChange(dl, dr);
        double s = (dl + dr) / 2;
        World.Box pushed = null;
        boolean blocked = false;
        String blocker = null;
        if (Math.abs(s) > 1e-12 || Math.abs(dTheta) > 1e-12) {
            double nt = theta + dTheta;
            double nx = x + s * StrictMath.cos(nt);
            double ny = y + s * StrictMath.sin(nt);
            Polygon hull = Kurt2Body.hull(nx, ny, nt);
            World.Fixed f = world.fixedOverlap(hull);
            Polygon old = Kurt2Body.hull(x, y, theta);
            World.Box b = f == null ? inTheWay(hull, old, nx, ny) : null;
            if (f != null) {
                blocked = true;
                blocker = f.name();
            } else if (b != null) {
                // Pushed the way the hull moves: along the heading, or, turning on the spot, the way
                // the hull's point nearest the box swings.
                double px = StrictMath.cos(nt) * s;
                double py = StrictMath.sin(nt) * s;
                if (Math.abs(s) < 1e-9) {
                    px = -(b.y() - ny) * dTheta;
                    py = (b.x() - nx) * dTheta;
                }
                // Every box the hull would overlap is pushed, or the base is blocked: a box left
                // overlapping the hull (a second one beside the first) would be inside the base.
                for (int k = 0; b != null && k < MOST_BOXES_PUSHED; k++) {
                    double bx = px;
                    double by = py;
                    if (Math.abs(s) < 1e-9) {
                        bx = -(b.y() - ny) * dTheta;
                        by = (b.x() - nx) * dTheta;
                    }
                    if (b.heavy() || !push(b, hull, bx, by)) {
                        blocked = true;
                        blocker = "box " + b.name();
                        break;
                    }
                    pushed = b;
                    b = inTheWay(hull, old, nx, ny);
                }
                if (!blocked && b != null) {
                    blocked = true;
                    blocker = "box " + b.name();
                }
            }
            if (!blocked) {
                x = nx;
                y = ny;
                theta = nt;
                ticksLeft += geometry.ticks(dl);
                ticksRight += geometry.ticks(dr);
                if (StrictMath.hypot(x - blockedX, y - blockedY) > CONTACT_RELEASE
                        || Math.abs(theta - blockedTheta) > CONTACT_RELEASE_ANGLE) {
                    frontBlocked = backBlocked = frontBumper = backBumper = false;
                }
                // A bumper springs back once the base moves away from what it touched.
                if (s > 1e-12) {
                    backBlocked = backBumper = false;
                } else if (s < -1e-12) {
                    frontBlocked = frontBumper = false;
                }
            } else {
                left = right = 0;
                blockedX = x;
                blockedY = y;
                blockedTheta = theta;
                sinceBlocked = 0;
                if (s > 0) {
                    frontBlocked = true;
                } else if (s < 0) {
                    backBlocked = true;
                }
            }
        }
        if (sinceBlocked < Integer.MAX_VALUE) {
            sinceBlocked++;
        }
        boolean commanded = Math.abs(targetLeft) > COMMANDED || Math.abs(targetRight) > COMMANDED;
        // Blocked in the last STALL_HOLD sub-steps: the wheels creeping up to the obstacle again in
        // between do not end the stall.
        boolean nowStalling = commanded && sinceBlocked <= STALL_HOLD;
        if (nowStalling && !stalling) {
            events.add(new Event(now, EventKind.STALL, blocker != null ? blocker : lastBlocker, 0));
        }
        if (blocker != null) {
            lastBlocker = blocker;
        }
        stalling = nowStalling;
        double load = pushed == null ? 0 : FRICTION * pushed.mass() * GRAVITY / 2 * CURRENT_PER_NEWTON;
        currentLeft = follow(currentLeft, steady(left, targetLeft, load), h);
        currentRight = follow(currentRight, steady(right, targetRight, load), h);
        double mean = (currentLeft + currentRight) / 2;
        if (frontBlocked && mean >= BUMPER_CURRENT_MA) {
            frontBumper = true;
        }
        if (backBlocked && mean >= BUMPER_CURRENT_MA) {
            backBumper = true;
        }
    }

    private double steady(double speed, double target, double load) {
        if (stalling && Math.abs(target) > COMMANDED) {
            return STALL_CURRENT_MA;
        }
        return IDLE_CURRENT_MA + CURRENT_PER_SPEED * Math.abs(speed) + load;
    }

    private static double follow(double current, double steady, double h) {
        return current + (steady - current) * Math.min(1, h / CURRENT_TIME_CONSTANT);
    }

    /**
     * The first box the hull moved to ({@code hull}, centre nx, ny) overlaps, but not one the hull
     * moves away from: a box that already overlaps the hull where it is ({@code old}; left there by a
     * chain of pushed boxes, say) and whose centre is further from the hull's new centre than from
     * its old one. Backing away from a box lodged at the front frees the base instead of pushing the
     * box into it.
     */
    private World.Box inTheWay(Polygon hull, Polygon old, double nx, double ny) {
        for (World.Box b : world.boxes()) {
            Polygon shape = b.shapeAt(b.x(), b.y());
            if (!shape.overlaps(hull)) {
                continue;
            }
            boolean receding = shape.overlaps(old)
                    && StrictMath.hypot(b.x() - nx, b.y() - ny) > StrictMath.hypot(b.x() - x, b.y() - y) + 1e-9;
            if (!receding) {
                return b;
            }
        }
        return null;
    }

    /**
     * Pushes {@code b} out of the hull's way in the direction (px, py), whose length is the hull's
     * motion: the smallest of a few growing shifts that clears the hull and hits nothing. Where the
     * box would hit something, it slides off to the side, as a small box does against a wall: the
     * push is tried turned by {@link #SLIDE_ANGLES} either way. A box that can go nowhere is pinned.
     */
    private boolean push(World.Box b, Polygon hull, double px, double py) {
        double step = StrictMath.hypot(px, py);
        if (step < 1e-12) {
            return false;
        }
        double ux = px / step;
        double uy = py / step;
        for (double degrees : SLIDE_ANGLES) {
            for (int side : degrees == 0 ? new int[] {1} : new int[] {1, -1}) {
                double a = Math.toRadians(degrees * side);
                double vx = ux * StrictMath.cos(a) - uy * StrictMath.sin(a);
                double vy = ux * StrictMath.sin(a) + uy * StrictMath.cos(a);
                double d = shiftClearing(b, hull, vx, vy, step);
                if (d > 0 && world.tryMove(b, vx * d, vy * d)) {
                    Push p = pushes.computeIfAbsent(b, k -> new Push());
                    p.distance += d;
                    p.movedThisStep = true;
                    return true;
                }
            }
        }
        return false;
    }

    /** The smallest of step, 2 step, 4 step, … (up to step + 1 cm) moving b along (vx, vy) clear of the hull, or 0. */
    private static double shiftClearing(World.Box b, Polygon hull, double vx, double vy, double step) {
        for (double d = step; d <= step + 0.01; d *= 2) {
            if (!b.shapeAt(b.x() + vx * d, b.y() + vy * d).overlaps(hull)) {
                return d;
            }
        }
        return 0;
    }

    /** A push is stamped with the step it began in, and logged once a step passes without it. */
    private void finishPushes(long now) {
        for (var it = pushes.entrySet().iterator(); it.hasNext();) {
            var e = it.next();
            Push p = e.getValue();
            if (p.startMillis < 0) {
                p.startMillis = now;
            }
            if (!p.movedThisStep) {
                events.add(new Event(p.startMillis, EventKind.PUSH, e.getKey().name(), p.distance));
                it.remove();
            } else {
                p.movedThisStep = false;
            }
        }
    }

    private void experimenter(long now) {
        double limit = world.experimenterDistance();
        if (!Double.isFinite(limit)) {
            return;
        }
        Polygon hull = Kurt2Body.hull(x, y, theta);
        for (World.Box b : world.boxes()) {
            if (b.heavy() || b.displacement() <= limit || pushes.containsKey(b)) {
                continue;
            }
            if (StrictMath.hypot(b.x() - x, b.y() - y) < World.EXPERIMENTER_CLEARANCE
                    || StrictMath.hypot(b.markX() - x, b.markY() - y) < World.EXPERIMENTER_CLEARANCE) {
                continue;
            }
            double moved = b.displacement();
            if (world.tryReset(b, hull)) {
                events.add(new Event(now, EventKind.RESET, b.name(), moved));
            }
        }
    }

    /**
     * The ground truth of [{@code fromMillis}, {@code toMillis}]: BLOCKED if the base began to stall
     * in it, else PUSHED if a push of at least {@value #PUSH_MINIMUM} m began in it (one still going
     * on counts with the distance so far), else FREE.
     */
    public Outcome outcome(long fromMillis, long toMillis) {
        boolean pushedBox = false;
        for (Event e : events) {
            if (e.millis() < fromMillis || e.millis() > toMillis) {
                continue;
            }
            if (e.kind() == EventKind.STALL) {
                return Outcome.BLOCKED;
            }
            if (e.kind() == EventKind.PUSH && e.distance() >= PUSH_MINIMUM) {
                pushedBox = true;
            }
        }
        for (Push p : pushes.values()) {
            if (p.startMillis >= fromMillis && p.startMillis <= toMillis && p.distance >= PUSH_MINIMUM) {
                pushedBox = true;
            }
        }
        return pushedBox ? Outcome.PUSHED : Outcome.FREE;
    }

    /**
     * Takes the whole encoder ticks travelled since the last call (the fraction stays for the next).
     *
     * @return left and right ticks
     */
    public int[] takeTicks() {
        int l = (int) Math.round(ticksLeft);
        int r = (int) Math.round(ticksRight);
        ticksLeft -= l;
        ticksRight -= r;
        return new int[] {l, r};
    }

    /**
     * The distance (m) the sensor at {@code mount} measures: the nearest surface along its ray
     * (infrared) or across its cone (ultrasound), {@link Double#POSITIVE_INFINITY} when nothing is
     * within its cast.
     */
    public double range(Kurt2Body.Mount mount) {
        double c = StrictMath.cos(theta);
        double s = StrictMath.sin(theta);
        double ox = x + mount.x() * c - mount.y() * s;
        double oy = y + mount.x() * s + mount.y() * c;
        double dir = theta + mount.direction();
        if (mount.channel() != macs.ofai.robot.kurt2.AdcChannel.ULTRASOUND_FRONT) {
            double d = world.raycast(ox, oy, dir);
            return d <= INFRARED_CAST ? d : Double.POSITIVE_INFINITY;
        }
        double best = Double.POSITIVE_INFINITY;
        int n = Kurt2Body.ULTRASOUND_RAYS;
        for (int i = 0; i < n; i++) {
            double off = -Kurt2Body.ULTRASOUND_HALF_CONE + 2 * Kurt2Body.ULTRASOUND_HALF_CONE * i / (n - 1);
            best = Math.min(best, world.raycast(ox, oy, dir + off));
        }
        return best <= ULTRASOUND_CAST ? best : Double.POSITIVE_INFINITY;
    }

    /** The bumper bits: 1 front, 2 back. */
    public int bumpers() {
        return (frontBumper ? 1 : 0) | (backBumper ? 2 : 0);
    }

    /** Whether the base is stalling (blocked while a speed is commanded). */
    public boolean stalling() {
        return stalling;
    }

    public double x() {
        return x;
    }

    public double y() {
        return y;
    }

    /** Heading, radians counter-clockwise, not wrapped. */
    public double theta() {
        return theta;
    }

    /** The actual speeds of the wheel sides, m/s. */
    public double[] wheelSpeeds() {
        return new double[] {left, right};
    }

    /** The commanded speeds of the wheel sides, m/s. */
    public double[] targets() {
        return new double[] {targetLeft, targetRight};
    }

    /** The motor currents, mA, left and right. */
    public double[] currents() {
        return new double[] {currentLeft, currentRight};
    }

    /** Resets the model's counters as a microcontroller reset does: the wheels stop. */
    public void reset() {
        brake();
    }

    /** The events so far (a copy). */
    public List<Event> events() {
        return List.copyOf(events);
    }

    public World world() {
        return world;
    }

    /** 10 ms steps taken. */
    public long steps() {
        return steps;
    }
}
