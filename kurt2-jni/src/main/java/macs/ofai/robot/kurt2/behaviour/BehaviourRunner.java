package macs.ofai.robot.kurt2.behaviour;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;

import macs.ofai.robot.kurt2.Kurt2;
import macs.ofai.robot.kurt2.Kurt2Sensor;
import macs.ofai.robot.kurt2.Odometry;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Applies one {@link Behaviour} at a time on a {@link Kurt2} driver, closed-loop on its odometry,
 * and reports the behaviour state: the behaviour's name while it is active, none otherwise.
 *
 * <p>{@link #update()} is the control step, due every {@value #CONTROL_PERIOD_MS} ms of the
 * driver's clock (by a thread in real time, by a {@link macs.ofai.robot.kurt2.Kurt2Lockstep} task
 * in simulated time); each step commands the base well inside its 0.6 s timeout. A move slows down
 * near its goal and ends once the base is at rest there.
 *
 * <p>The safety stop, as a real base must have it: the runner watches every BUMPERC frame as the
 * driver decodes it and, when a bumper on the side the base moves towards closes (any bumper
 * during a turn), commands zero speed at once, before the next control step; the behaviour then
 * ends {@link Result#SAFETY_STOP} when the base is at rest. A base that makes no progress for
 * {@value #STALL_MILLIS} ms while commanded is stopped too ({@link Result#STALLED}), a move that
 * takes far longer than it should ends {@link Result#TIMEOUT}, a driver fault {@link Result#FAULT}.
 * Thread-safe.
 */
public final class BehaviourRunner {
    private static final Logger LOG = LoggerFactory.getLogger(BehaviourRunner.class);

    /** The control step, ms. */
    public static final long CONTROL_PERIOD_MS = 20;
    /** No progress for this long while commanded: stalled. */
    public static final long STALL_MILLIS = 500;
    /** A move is done within this distance of its goal, m. */
    public static final double DISTANCE_TOLERANCE = 0.005;
    /** A turn is done within this angle of its goal, rad. */
    public static final double ANGLE_TOLERANCE = 0.005;

    /** How an application ended. */
    public enum Result {
        /** The goal was reached. */
        COMPLETED,
        /** A bumper closed: the base was stopped at once. */
        SAFETY_STOP,
        /** The base made no progress while commanded: stopped. */
        STALLED,
        /** The move took far longer than it should: stopped. */
        TIMEOUT,
        /** The driver faulted (bus lost): stopped. */
        FAULT
    }

    /**
     * One application of a behaviour: what, when (ms of the driver's clock), how it ended and the
     * odometry poses at its begin and end.
     */
    public record Application(Behaviour behaviour, long beginMillis, long endMillis, Result result,
            Odometry.Pose start, Odometry.Pose end) {
    }

    private final Kurt2 base;
    private final List<Consumer<Application>> listeners = new CopyOnWriteArrayList<>();

    private Behaviour active;
    private long beginMillis;
    private Odometry.Pose start;
    private Odometry.Pose previous;
    private long lastProgressMillis;
    private Odometry.Pose progressPose;
    private long deadlineMillis;
    /** +1 forward, -1 backward, 0 turning or stopped: the way the base moves now. */
    private int direction;
    /** The bumper bits of the last BUMPERC frame. */
    private int bumpers;
    /** Whether the last control step commanded a motion (for the stall check). */
    private boolean commanding;
    private boolean safetyStop;
    private Result ending;
    private Application last;
    private long applications;

    /** A runner on {@code base}; it watches the base's bumpers from now on. */
    public BehaviourRunner(Kurt2 base) {
        this.base = base;
        base.addSensorListener(this::sensed);
    }

    /**
     * The safety stop, on the thread that decodes the frame: moving forward, the front bumper;
     * backward, the back one; turning, a bumper that closes.
     */
    private synchronized void sensed(Kurt2Sensor s) {
        if (!(s instanceof Kurt2Sensor.Bumpers b)) {
            return;
        }
        int closed = b.bumpers() & ~bumpers;
        bumpers = b.bumpers();
        if (active == null || safetyStop) {
            return;
        }
        boolean hit = switch (active) {
            case Behaviour.DriveForward d -> b.pressed(0);
            case Behaviour.Escape d -> b.pressed(0);
            case Behaviour.BackOff d -> b.pressed(1);
            case Behaviour.Turn t -> closed != 0;
        };
        if (hit) {
            safetyStop = true;
            base.stop();
        }
    }

    /**
     * Starts applying {@code b} now.
     *
     * @throws IllegalStateException while another behaviour is active
     */
    public synchronized void start(Behaviour b) {
        if (active != null) {
            throw new IllegalStateException("cannot start " + b.name() + ": " + active.name() + " is active");
        }
        long now = base.clock().millis();
        active = b;
        beginMillis = now;
        start = base.pose();
        previous = start;
        progressPose = start;
        lastProgressMillis = now;
        safetyStop = false;
        ending = null;
        direction = 0;
        commanding = false;
        deadlineMillis = now + (long) (expectedSeconds(b) * 3000) + 3000;
        applications++;
    }

    private double expectedSeconds(Behaviour b) {
        return switch (b) {
            case Behaviour.DriveForward d -> d.distance() / d.speed();
            case Behaviour.Escape d -> d.distance() / d.speed();
            case Behaviour.BackOff d -> d.distance() / d.speed();
            case Behaviour.Turn t -> Math.abs(t.angle()) / t.rate();
        };
    }

    /** The control step: see the class comment. */
    public synchronized void update() {
        if (active == null) {
            return;
        }
        long now = base.clock().millis();
        Odometry.Pose p = base.pose();
        boolean atRest = StrictMath.hypot(p.x() - previous.x(), p.y() - previous.y()) < 1e-4
                && Math.abs(p.theta() - previous.theta()) < 1e-4;
        previous = p;
        if (StrictMath.hypot(p.x() - progressPose.x(), p.y() - progressPose.y()) > 5e-4
                || Math.abs(p.theta() - progressPose.theta()) > 2e-3) {
            progressPose = p;
            lastProgressMillis = now;
        }
        if (ending == null) {
            if (base.state() != Kurt2.State.RUNNING) {
                ending = Result.FAULT;
            } else if (safetyStop) {
                ending = Result.SAFETY_STOP;
            } else if (commanding && now - lastProgressMillis > STALL_MILLIS) {
                ending = Result.STALLED;
            } else if (now > deadlineMillis) {
                ending = Result.TIMEOUT;
            }
        }
        if (ending != null) {
            halt();
            if (atRest || ending == Result.FAULT) {
                finish(now, p, ending);
            }
            return;
        }
        if (control(p)) {
            halt();
            if (atRest) {
                finish(now, p, Result.COMPLETED);
            }
        } else {
            if (!commanding) {
                lastProgressMillis = now; // the stall clock starts with the motion
            }
            commanding = true;
        }
    }

    /** Commands the base towards the goal; true when the goal is reached (the base is to stop). */
    private boolean control(Odometry.Pose p) {
        switch (active) {
            case Behaviour.DriveForward d -> {
                return line(p, d.distance(), d.speed(), 1);
            }
            case Behaviour.Escape d -> {
                return line(p, d.distance(), d.speed(), 1);
            }
            case Behaviour.BackOff d -> {
                return line(p, d.distance(), d.speed(), -1);
            }
            case Behaviour.Turn t -> {
                double err = start.theta() + t.angle() - p.theta();
                if (Math.abs(err) <= ANGLE_TOLERANCE) {
                    return true;
                }
                // setVelocity(0, w) turns the base at 2 * adaptation * w (the wheels at -/+ axis * w).
                double rate = Math.signum(err) * Math.max(0.05, Math.min(t.rate(), 2 * Math.abs(err)));
                base.setVelocity(0, rate / (2 * base.geometry().turningAdaptation()));
                return false;
            }
        }
    }

    private boolean line(Odometry.Pose p, double distance, double speed, int sign) {
        double h = start.theta();
        double travelled = sign * ((p.x() - start.x()) * StrictMath.cos(h) + (p.y() - start.y()) * StrictMath.sin(h));
        double remaining = distance - travelled;
        if (remaining <= DISTANCE_TOLERANCE) {
            return true;
        }
        double v = sign * Math.max(0.03, Math.min(speed, 1.5 * remaining));
        base.setVelocity(v, 0.5 * Math.IEEEremainder(h - p.theta(), 2 * Math.PI));
        direction = sign;
        return false;
    }

    private void halt() {
        base.stop();
        direction = 0;
        commanding = false;
    }

    private void finish(long now, Odometry.Pose p, Result result) {
        Application a = new Application(active, beginMillis, now, result, start, p);
        active = null;
        last = a;
        if (result != Result.COMPLETED) {
            LOG.debug("{} ended {} after {} ms", a.behaviour().name(), result, now - a.beginMillis());
        }
        for (Consumer<Application> l : listeners) {
            l.accept(a);
        }
    }

    /** The name of the active behaviour, or null when the runner is idle: the behaviour state. */
    public synchronized String activeBehaviour() {
        return active == null ? null : active.name();
    }

    /**
     * How the runner last stopped the base on its own, from that moment until the next behaviour
     * starts: {@value #STOP_SAFETY} a safety stop (a bumper closed), {@value #STOP_STALL} a stall,
     * {@value #STOP_NONE} neither (the behaviour runs, or ended otherwise).
     */
    public synchronized int stopCode() {
        if (safetyStop || ending == Result.SAFETY_STOP) {
            return STOP_SAFETY;
        }
        return ending == Result.STALLED ? STOP_STALL : STOP_NONE;
    }

    /** {@link #stopCode()}: not stopped by the runner. */
    public static final int STOP_NONE = 0;
    /** {@link #stopCode()}: a safety stop. */
    public static final int STOP_SAFETY = 1;
    /** {@link #stopCode()}: a stall. */
    public static final int STOP_STALL = 2;

    /** Whether no behaviour is active. */
    public synchronized boolean idle() {
        return active == null;
    }

    /** The last application that ended, or null. */
    public synchronized Application lastApplication() {
        return last;
    }

    /** Applications started so far. */
    public synchronized long applications() {
        return applications;
    }

    /** Calls {@code listener} with every application as it ends (under the runner's lock: keep it short). */
    public void addListener(Consumer<Application> listener) {
        listeners.add(listener);
    }

    /** The driver the runner moves. */
    public Kurt2 base() {
        return base;
    }
}
