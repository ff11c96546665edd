package macs.ofai.robot.kurt2.behaviour;

import java.util.Random;

import macs.ofai.robot.kurt2.AdcChannel;
import macs.ofai.robot.kurt2.Kurt2;
import macs.ofai.robot.kurt2.Kurt2Protocol;
import macs.ofai.robot.kurt2.Odometry;

/**
 * Explores with the three behaviours, so that drive-forward is applied from ever new poses and
 * its outcomes can be learned: turn by a random angle, look ahead, drive forward when the view is
 * plain, back off after touching something, and so on, with a pause at rest between any two
 * applications (so that each one's pre- and post-application phases show the base still).
 *
 * <p>Looking ahead uses only the base's own front sensors. The view is plain when the ultrasound
 * hears nothing nearer than {@link Settings#clearCm} and neither front infrared sensor sees
 * anything (the way ahead looks free), or when the ultrasound hears something within
 * {@link Settings#closeCm} and the two front infrared sensors agree: both see it (within
 * {@value #SAME_OBJECT_CM} cm of where the ultrasound hears it: something wide) or neither sees
 * anything (something narrow). Any other view (something at a middle distance, seen by one corner
 * only, or something seen behind it) is not tried: the base turns a little and looks again (by 3° to 10° when something
 * is close, to face it squarely, else by 15° to 60°). After drive-forward: back-off
 * when it stopped on its bumper or stalled or something is close ahead, else half the time a large
 * turn and half the time another look ahead (so that it comes close to what it saw afar); after
 * back-off: when the drive before it went the whole way (it pushed something), a small turn (2° to
 * 8°) half the time (to try the same thing again from a slightly different pose), else a large one.
 *
 * <p>Drive-forward is also tried from views that are not plain, {@link Settings#anyViewShare} of the
 * looks at one (so that what the world holds beyond the plain views is learned too).
 *
 * <p>Getting free. A base wedged against something (turns stall, back-offs stop on the back
 * bumper) can only get free ahead: after a back-off that stopped short the policy looks ahead, and
 * after {@value #STUCK} applications in a row that ended short it applies {@link Behaviour.Escape}
 * (ahead by the back-off distance) where the view is not plain. A base caught in a small place
 * (a gap, a dead end: every application ends well, but it gets nowhere) is stuck too: when the
 * last {@value #STUCK_WINDOW} applications, whatever they were, all began within
 * {@value #STUCK_RADIUS_M} m of one another (by the base's own odometry), the policy looks around
 * (turns by 45° eight times, measuring how far the way ahead is open each time), turns to the most
 * open heading and applies Escape over {@value #ESCAPE_M} m. {@link #escapes()} counts both.
 *
 * <p>{@link #update()} is called after the runner's every control step; seeded, so a run repeats.
 */
public final class ExplorationPolicy {

    /**
     * The policy's numbers.
     *
     * @param driveDistance m of drive-forward
     * @param driveSpeed    m/s of drive-forward
     * @param backOff       m of back-off
     * @param backSpeed     m/s of back-off
     * @param turnRate      rad/s of turns
     * @param pauseMillis   rest between two applications
     * @param clearCm       the way ahead looks free when the ultrasound hears nothing nearer
     * @param closeCm       something is close when the ultrasound hears it this near
     * @param anyViewShare  the share of looks at a view that is not plain after which drive-forward is tried all the same
     */
    public record Settings(double driveDistance, double driveSpeed, double backOff, double backSpeed, double turnRate,
            long pauseMillis, double clearCm, double closeCm, double anyViewShare) {
        /**
         * 0.6 m at 0.3 m/s, back 0.25 m at 0.2 m/s, turns at 0.8 rad/s, 1.5 s pauses, clear beyond 75 cm,
         * close within 35 cm, drive-forward from a fifth of the other views.
         */
        public static final Settings DEFAULT = new Settings(0.6, 0.3, 0.25, 0.2, 0.8, 1500, 75, 35, 0.2);

        public Settings {
            if (!(anyViewShare >= 0 && anyViewShare <= 1)) {
                throw new IllegalArgumentException("anyViewShare must be in [0, 1], not " + anyViewShare);
            }
        }

        /** These settings with drive-forward tried from {@code share} of the views that are not plain. */
        public Settings withAnyViewShare(double share) {
            return new Settings(driveDistance, driveSpeed, backOff, backSpeed, turnRate, pauseMillis, clearCm, closeCm, share);
        }
    }

    /** A front corner sees what the ultrasound hears when it sees it at most this much farther, cm. */
    static final double SAME_OBJECT_CM = 8;
    /** After this many applications in a row that ended short, the base is taken as wedged. */
    static final int STUCK = 4;
    /** Applications whose begins are looked at for being stuck in a small place. */
    static final int STUCK_WINDOW = 12;
    /** The base is stuck when the last {@value #STUCK_WINDOW} applications began this close together, m. */
    static final double STUCK_RADIUS_M = 0.35;
    /** How far an escape from a small place drives, m. */
    static final double ESCAPE_M = 1.0;
    /** The looks of an escape from a small place: one per 45°. */
    static final int SCAN_STEPS = 8;

    private final Kurt2 base;
    private final BehaviourRunner runner;
    private final Settings settings;
    private final Random random;
    private long restUntil = Long.MIN_VALUE;
    private boolean wasIdle;
    private long looks;
    private final java.util.Map<String, Long> views = new java.util.TreeMap<>();
    /** Whether the last drive-forward stopped before its goal. */
    private boolean stoppedShort;
    /** Whether the back-off under way was to see something from afar (look again after it). */
    private boolean lookAfterBackOff;
    /** Back-offs in a row to see something from afar. */
    private int approaches;
    /** Applications in a row that did not end COMPLETED. */
    private int failures;
    private long escapes;
    /** Where the last applications began (odometry x, y), oldest first. */
    private final java.util.ArrayDeque<double[]> begins = new java.util.ArrayDeque<>();
    /** Looks left in a look-around of an escape, -1 when none is under way. */
    private int scanLeft = -1;
    /** The most open heading of the look-around so far (odometry theta), and how open it is, cm. */
    private double openHeading;
    private double openCm;
    private long stuckEscapes;
    private long anyViewDrives;

    /** A policy moving {@code base} through {@code runner}. */
    public ExplorationPolicy(BehaviourRunner runner, Settings settings, long seed) {
        this.runner = runner;
        this.base = runner.base();
        this.settings = settings;
        this.random = new Random(seed);
    }

    /** Decides and starts the next behaviour when the runner is idle and the pause is over. */
    public void update() {
        if (!runner.idle()) {
            wasIdle = false;
            return;
        }
        long now = base.clock().millis();
        if (!wasIdle) {
            wasIdle = true;
            restUntil = now + settings.pauseMillis();
            return;
        }
        if (now < restUntil || base.state() != Kurt2.State.RUNNING) {
            return;
        }
        Odometry.Pose p = base.pose();
        begins.addLast(new double[] {p.x(), p.y()});
        while (begins.size() > STUCK_WINDOW) {
            begins.removeFirst();
        }
        runner.start(next(runner.lastApplication()));
    }

    /** Whether the last {@value #STUCK_WINDOW} applications (this one included) began within {@value #STUCK_RADIUS_M} m of one another. */
    private boolean stuckInSmallPlace() {
        if (begins.size() < STUCK_WINDOW) {
            return false;
        }
        for (double[] a : begins) {
            for (double[] b : begins) {
                if (StrictMath.hypot(a[0] - b[0], a[1] - b[1]) > STUCK_RADIUS_M) {
                    return false;
                }
            }
        }
        return true;
    }

    private Behaviour next(BehaviourRunner.Application last) {
        if (last == null) {
            return bigTurn();
        }
        failures = last.result() == BehaviourRunner.Result.COMPLETED ? 0 : failures + 1;
        if (scanLeft >= 0) {
            return lookAround(last);
        }
        if (stuckInSmallPlace() && !(last.behaviour() instanceof Behaviour.Escape)) {
            // Caught in a small place: look around, then get out the most open way.
            escapes++;
            stuckEscapes++;
            begins.clear();
            scanLeft = SCAN_STEPS;
            openCm = -1;
            return lookAround(last);
        }
        return switch (last.behaviour()) {
            case Behaviour.Turn t -> {
                if (last.result() == BehaviourRunner.Result.STALLED || last.result() == BehaviourRunner.Result.SAFETY_STOP) {
                    yield new Behaviour.BackOff(settings.backOff(), settings.backSpeed());
                }
                yield look();
            }
            case Behaviour.DriveForward d -> {
                stoppedShort = last.result() != BehaviourRunner.Result.COMPLETED;
                if (stoppedShort || ultrasoundCm() <= settings.closeCm()) {
                    yield new Behaviour.BackOff(settings.backOff(), settings.backSpeed());
                }
                // Something heard ahead: go on towards it; nothing: half the time elsewhere.
                yield Double.isFinite(ultrasoundCm()) || random.nextBoolean() ? look() : bigTurn();
            }
            case Behaviour.Escape e -> bigTurn();
            case Behaviour.BackOff b -> {
                if (last.result() != BehaviourRunner.Result.COMPLETED) {
                    // Backed into something: the way out is ahead.
                    lookAfterBackOff = false;
                    yield look();
                }
                if (lookAfterBackOff) {
                    lookAfterBackOff = false;
                    yield look();
                }
                yield !stoppedShort && random.nextBoolean() ? smallTurn(2, 8) : bigTurn();
            }
        };
    }

    /**
     * One step of a look-around: note how open the way ahead is at this heading and turn on by 45°;
     * after the eighth, turn to the most open heading; after that, escape that way.
     */
    private Behaviour lookAround(BehaviourRunner.Application last) {
        if (scanLeft == 0) { // turned to the most open heading
            scanLeft = -1;
            return new Behaviour.Escape(ESCAPE_M, settings.driveSpeed());
        }
        double open = openness();
        if (open > openCm) {
            openCm = open;
            openHeading = base.pose().theta();
        }
        if (--scanLeft > 0) {
            return new Behaviour.Turn(Math.toRadians(45), settings.turnRate());
        }
        double turn = Math.IEEEremainder(openHeading - base.pose().theta(), 2 * Math.PI);
        if (Math.abs(turn) < Math.toRadians(5)) {
            scanLeft = -1;
            return new Behaviour.Escape(ESCAPE_M, settings.driveSpeed());
        }
        return new Behaviour.Turn(turn, settings.turnRate());
    }

    /** How far the way ahead is open, cm: the ultrasound's distance, or a front corner's where it sees something nearer. */
    private double openness() {
        double us = ultrasoundCm();
        double open = Double.isInfinite(us) ? 400 : us;
        return Math.min(open, Math.min(infraredCm(AdcChannel.IR_LEFT_FRONT), infraredCm(AdcChannel.IR_RIGHT_FRONT)));
    }

    /**
     * Drive-forward when the view is plain; else something close but not plainly seen: a very small
     * turn (to face it squarely); something at a middle distance that both corners see alike: a
     * back-off (so that it is seen from afar, and then approached by a drive-forward), twice in a
     * row at most; anything else: a small turn.
     */
    private Behaviour look() {
        looks++;
        String view = describeView();
        views.merge(view, 1L, Long::sum);
        if (plainView()) {
            approaches = 0;
            return new Behaviour.DriveForward(settings.driveDistance(), settings.driveSpeed());
        }
        if (random.nextDouble() < settings.anyViewShare()) {
            approaches = 0;
            anyViewDrives++;
            return new Behaviour.DriveForward(settings.driveDistance(), settings.driveSpeed());
        }
        if (failures >= STUCK) {
            // Wedged (turns and back-offs blocked): only driving ahead frees the base.
            escapes++;
            failures = 0;
            return new Behaviour.Escape(settings.backOff(), settings.backSpeed());
        }
        double us = ultrasoundCm();
        if (us <= settings.closeCm()) {
            return smallTurn(3, 10);
        }
        boolean alike = view.endsWith("--") || view.endsWith("nn");
        if (us < settings.clearCm() && alike && approaches < 2) {
            approaches++;
            lookAfterBackOff = true;
            return new Behaviour.BackOff(settings.backOff(), settings.backSpeed());
        }
        approaches = 0;
        return smallTurn(15, 60);
    }

    /** Whether the view ahead is plain (see the class comment). */
    boolean plainView() {
        double us = ultrasoundCm();
        double left = infraredCm(AdcChannel.IR_LEFT_FRONT);
        double right = infraredCm(AdcChannel.IR_RIGHT_FRONT);
        if (us >= settings.clearCm()) {
            return Double.isInfinite(left) && Double.isInfinite(right);
        }
        if (us > settings.closeCm()) {
            return false;
        }
        // Both corners see what the ultrasound hears (something wide), or neither sees anything
        // (something narrow); a corner that sees something behind it is no plain view.
        boolean leftNear = left <= us + SAME_OBJECT_CM;
        boolean rightNear = right <= us + SAME_OBJECT_CM;
        return leftNear && rightNear || Double.isInfinite(left) && Double.isInfinite(right);
    }

    /** The ultrasound's distance, cm: its near limit for anything nearer, infinity when it hears nothing. */
    private double ultrasoundCm() {
        int raw = base.adc(AdcChannel.ULTRASOUND_FRONT);
        if (raw < 0 || raw > 1000) {
            return Double.POSITIVE_INFINITY;
        }
        return Kurt2Protocol.ultrasoundCm(Math.max(100, raw));
    }

    /** An infrared sensor's distance, cm: its near limit for anything nearer, infinity when it sees nothing. */
    private double infraredCm(AdcChannel c) {
        int raw = base.adc(c);
        if (raw < 100) {
            return Double.POSITIVE_INFINITY;
        }
        return Kurt2Protocol.infraredCm(Math.min(800, raw));
    }

    private Behaviour bigTurn() {
        double a = Math.toRadians(30 + random.nextDouble() * 150);
        return new Behaviour.Turn(random.nextBoolean() ? a : -a, settings.turnRate());
    }

    private Behaviour smallTurn(double minDegrees, double maxDegrees) {
        double a = Math.toRadians(minDegrees + random.nextDouble() * (maxDegrees - minDegrees));
        return new Behaviour.Turn(random.nextBoolean() ? a : -a, settings.turnRate());
    }

    /**
     * How often the base was wedged ({@value #STUCK} applications in a row ended short, the view
     * ahead not plain) and applied escape to get free.
     */
    public long escapes() {
        return escapes;
    }

    /** How often the base was caught in a small place and looked around to escape (part of {@link #escapes()}). */
    public long stuckEscapes() {
        return stuckEscapes;
    }

    /** How often drive-forward was tried from a view that was not plain. */
    public long anyViewDrives() {
        return anyViewDrives;
    }

    /** How often the policy looked ahead. */
    public long looks() {
        return looks;
    }

    /**
     * How often each kind of view was seen when looking ahead: "clear", "far", "middle", "close"
     * for what the ultrasound hears (nothing, beyond clearCm, between, within closeCm), then what
     * the left and right front corners see ("-" nothing, "n" what the ultrasound hears, "b" something
     * behind it).
     */
    public java.util.Map<String, Long> views() {
        return java.util.Collections.unmodifiableMap(views);
    }

    private String describeView() {
        double us = ultrasoundCm();
        String band = Double.isInfinite(us) ? "clear" : us >= settings.clearCm() ? "far" : us > settings.closeCm() ? "middle" : "close";
        return band + " " + corner(infraredCm(AdcChannel.IR_LEFT_FRONT), us) + corner(infraredCm(AdcChannel.IR_RIGHT_FRONT), us);
    }

    private static String corner(double cm, double us) {
        return Double.isInfinite(cm) ? "-" : cm <= us + SAME_OBJECT_CM ? "n" : "b";
    }
}
