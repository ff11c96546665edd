package macs.ofai.robot.kurt2;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import macs.ofai.learning.data.GenericTrajectory;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The Kurt2 base driver over a {@link CanBus}: sends the speed command and decodes the sensor
 * frames into odometry, latest readings and GenericTrajectories (IDs in {@link Kurt2Channels}).
 *
 * <p>Safety, as the public driver does it (no firmware watchdog is documented):
 * <ul>
 * <li>the current speed command is re-sent every {@value #COMMAND_PERIOD_MS} ms as a SPEED_CM frame
 * (ω = 0, anti-windup bit set);</li>
 * <li>when no command came from the caller for {@value #COMMAND_TIMEOUT_MS} ms, the command drops
 * to zero speed;</li>
 * <li>on bus loss (a send or receive fails, or the base stays silent for {@value #BASE_SILENT_MS} ms)
 * the command is dropped and the RAW hard stop is sent every period until one send succeeds; the
 * driver then re-sends zero speed until the caller commands again;</li>
 * <li>{@link #close()} stops the command and sends the hard stop until a send succeeds (at most
 * {@value #CLOSE_DEADLINE_MS} ms).</li>
 * </ul>
 * The driver owns the bus it is given and closes it on {@link #close()}. Thread-safe.
 *
 * <p>Two ways to run: {@link #Kurt2(CanBus, Kurt2Geometry)} starts a sender thread (every
 * {@value #COMMAND_PERIOD_MS} ms) and a receiver thread on the machine's clock, as on the robot;
 * {@link #stepped} starts none, and a lockstep loop ({@link Kurt2Lockstep}) calls
 * {@link #receiveFrames} and {@link #sendPeriod} as its {@link SimulatedClock} advances. The rules
 * above are the same in both, read off the driver's {@link Kurt2Clock}: a simulated base runs faster
 * than real time with the driver's timing unchanged.
 */
public final class Kurt2 implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(Kurt2.class);

    /** How often the command is re-sent. */
    public static final long COMMAND_PERIOD_MS = 10;
    /** No command from the caller for this long: zero speed. */
    public static final long COMMAND_TIMEOUT_MS = 600;
    /** No frame from the base for this long: the base is off, treated as bus loss. */
    public static final long BASE_SILENT_MS = 5000;
    /** The receive buffer the driver asks for. */
    public static final int RECEIVE_BUFFER_BYTES = 4 << 20;
    /** How long close() tries to get the hard stop out. */
    public static final long CLOSE_DEADLINE_MS = 1000;

    /** The driver's state. */
    public enum State {
        /** Commands go out every period. */
        RUNNING,
        /** The bus was lost: the hard stop is being sent until a send succeeds. */
        FAULT,
        /** Closed. */
        CLOSED
    }

    /** Why the driver went to {@link State#FAULT}; {@code cause} is null when the base went silent. */
    public record Fault(long timeMillis, String reason, CanException cause) {
    }

    private final CanBus bus;
    private final Kurt2Geometry geometry;
    private final Kurt2Clock clock;
    /** Null when stepped. */
    private final ScheduledExecutorService sender;
    /** Null when stepped. */
    private final Thread receiver;
    private final Odometry odometry;
    private final Kurt2Recording recording = new Kurt2Recording();
    private final Map<Class<?>, Kurt2Sensor> latest = new HashMap<>();
    private final int[] adc = new int[16];
    private long encoderLeft;
    private long encoderRight;
    private final List<Consumer<Kurt2Sensor>> listeners = new CopyOnWriteArrayList<>();

    private final Object commandLock = new Object();
    private Kurt2Command command;
    private boolean commandIsZero = true;
    private long lastCommandNanos;
    private volatile State state = State.RUNNING;
    private volatile Fault lastFault;
    private volatile long lastFrameNanos;
    private volatile long framesReceived;
    private volatile long malformedFrames;
    private volatile long commandsSent;
    private final java.util.concurrent.atomic.AtomicLong framesSent = new java.util.concurrent.atomic.AtomicLong();
    private volatile long timeouts;

    /**
     * Starts the driver on {@code bus}: a sender thread (every 10 ms) and a receiver thread, on the
     * machine's clock. Sets the bus's filters to the base's frames (IDs 0x004–0x01E).
     *
     * @throws CanException when the filters cannot be set
     */
    public Kurt2(CanBus bus, Kurt2Geometry geometry) throws CanException {
        this(bus, geometry, Kurt2Clock.SYSTEM, true);
    }

    /**
     * The driver on {@code bus} without threads of its own, on {@code clock}: the caller receives
     * with {@link #receiveFrames} and calls {@link #sendPeriod} every {@value #COMMAND_PERIOD_MS} ms
     * of that clock.
     *
     * @throws CanException when the filters cannot be set
     */
    public static Kurt2 stepped(CanBus bus, Kurt2Geometry geometry, Kurt2Clock clock) throws CanException {
        return new Kurt2(bus, geometry, clock, false);
    }

    private Kurt2(CanBus bus, Kurt2Geometry geometry, Kurt2Clock clock, boolean threads) throws CanException {
        this.bus = bus;
        this.geometry = geometry;
        this.clock = clock;
        this.odometry = new Odometry(geometry);
        java.util.Arrays.fill(adc, -1);
        // 0x000-0x01F covers every base-to-host frame; the control frames of other hosts are not ours.
        bus.setFilters(List.of(CanFilter.standardMasked(0x000, 0x7E0)));
        // Room for a pause of the JVM: the base sends about 1100 frames a second.
        try {
            bus.setReceiveBufferSize(RECEIVE_BUFFER_BYTES);
        } catch (CanException e) {
            LOG.warn("Kurt2 on {}: cannot enlarge the receive buffer: {}", bus.name(), e.getMessage());
        }
        this.command = zero();
        this.lastCommandNanos = clock.nanoTime();
        this.lastFrameNanos = clock.nanoTime();
        if (!threads) {
            this.sender = null;
            this.receiver = null;
            return;
        }
        this.sender = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "kurt2-sender-" + bus.name());
            t.setDaemon(true);
            t.setPriority(Thread.MAX_PRIORITY);
            return t;
        });
        this.receiver = new Thread(this::receiveLoop, "kurt2-receiver-" + bus.name());
        this.receiver.setDaemon(true);
        this.receiver.start();
        this.sender.scheduleAtFixedRate(this::tick, 0, COMMAND_PERIOD_MS, TimeUnit.MILLISECONDS);
    }

    /**
     * The driver on SocketCAN interface {@code interfaceName} (e.g. "can0"), its socket opened with
     * the {@value #RECEIVE_BUFFER_BYTES}-byte receive queue before the bind.
     *
     * @throws CanException with errno when the interface cannot be opened
     */
    public static Kurt2 open(String interfaceName, Kurt2Geometry geometry) throws CanException {
        SocketCanBus bus = SocketCanBus.open(interfaceName, RECEIVE_BUFFER_BYTES);
        try {
            return new Kurt2(bus, geometry);
        } catch (CanException | RuntimeException e) {
            bus.close();
            throw e;
        }
    }

    private static Kurt2Command zero() {
        return Kurt2Command.SpeedCm.of(0, 0);
    }

    // ------------------------------------------------------------------ commands

    /**
     * Commands body speed {@code v} (m/s) and turn rate {@code omega} (rad/s), mapped to wheel
     * speeds v ∓ axis·ω as the public driver does. The command holds for {@value #COMMAND_TIMEOUT_MS} ms.
     *
     * @throws IllegalStateException when closed
     */
    public void setVelocity(double v, double omega) {
        double[] w = geometry.wheelSpeeds(v, omega);
        setWheelSpeeds(w[0], w[1]);
    }

    /**
     * Commands the wheel speeds in m/s (sent in whole cm/s). Holds for {@value #COMMAND_TIMEOUT_MS} ms.
     *
     * @throws IllegalArgumentException when a speed is not finite or exceeds ±327 m/s
     * @throws IllegalStateException    when closed
     */
    public void setWheelSpeeds(double left, double right) {
        if (!Double.isFinite(left) || !Double.isFinite(right)) {
            throw new IllegalArgumentException("wheel speeds must be finite: " + left + ", " + right);
        }
        int l = (int) Math.round(left * 100);
        int r = (int) Math.round(right * 100);
        setCommand(Kurt2Command.SpeedCm.of(l, r), l == 0 && r == 0);
    }

    /** Commands a RAW (PWM) frame, re-sent like a speed command. */
    public void setRaw(Kurt2Command.Raw raw) {
        setPeriodicCommand(raw);
    }

    /**
     * Commands any motion frame (RAW, SPEED or SPEED_CM), re-sent every period and dropped to zero
     * speed after {@value #COMMAND_TIMEOUT_MS} ms without a new command.
     *
     * @throws IllegalArgumentException for a command that is not a motion frame (send those with {@link #send})
     */
    public void setPeriodicCommand(Kurt2Command c) {
        boolean zero = switch (c) {
            case Kurt2Command.Raw r -> r.leftPwm() == Kurt2Command.PWM_STOP && r.rightPwm() == Kurt2Command.PWM_STOP;
            case Kurt2Command.Speed s -> s.left() == 0 && s.right() == 0;
            case Kurt2Command.SpeedCm s -> s.leftCmPerS() == 0 && s.rightCmPerS() == 0;
            default -> throw new IllegalArgumentException(c + " is not a motion command (RAW, SPEED, SPEED_CM)");
        };
        setCommand(c, zero);
    }

    /** Zero speed now. */
    public void stop() {
        setCommand(zero(), true);
    }

    private void setCommand(Kurt2Command c, boolean isZero) {
        checkOpen();
        synchronized (commandLock) {
            command = c;
            commandIsZero = isZero;
            lastCommandNanos = clock.nanoTime();
        }
    }

    /**
     * Sends one frame now (reset, gyro commands, float commands, SETROTUNIT), outside the periodic command.
     *
     * @throws CanException when the send fails (the driver also goes to FAULT)
     */
    public void send(Kurt2Command c) throws CanException {
        checkOpen();
        try {
            bus.send(c.encode());
            framesSent.incrementAndGet();
        } catch (CanException e) {
            fault("send of " + c + " failed", e);
            throw e;
        }
    }

    /** Resets the microcontroller. */
    public void reset() throws CanException {
        send(new Kurt2Command.Reset());
    }

    /** Calibrates the gyro. */
    public void gyroCalibrate() throws CanException {
        send(new Kurt2Command.GyroCalibrate());
    }

    /** Resets the gyro angle. */
    public void gyroReset() throws CanException {
        send(new Kurt2Command.GyroReset());
    }

    /** Turns the rotation unit at {@code omega} rad/s. */
    public void setRotationUnit(double omega) throws CanException {
        send(Kurt2Command.SetRotationUnit.ofRadPerSecond(omega));
    }

    private void checkOpen() {
        if (state == State.CLOSED) {
            throw new IllegalStateException("the Kurt2 driver on " + bus.name() + " is closed");
        }
    }

    /**
     * Stepped mode: the work of one command period now (the command timeout, the fault's hard
     * stop, the command sent).
     *
     * @throws IllegalStateException when the driver runs its own threads
     */
    public void sendPeriod() {
        requireStepped("sendPeriod");
        tick();
    }

    private void requireStepped(String what) {
        if (sender != null) {
            throw new IllegalStateException(what + ": the driver on " + bus.name() + " runs its own threads");
        }
    }

    private void tick() {
        try {
            if (state == State.CLOSED) {
                return;
            }
            long now = clock.nanoTime();
            if (now - lastFrameNanos > TimeUnit.MILLISECONDS.toNanos(BASE_SILENT_MS) && state == State.RUNNING) {
                fault("no frame from the base for " + BASE_SILENT_MS + " ms (is it switched on?)", null);
                lastFrameNanos = now; // one fault per silent period
            }
            if (state == State.FAULT) {
                try {
                    bus.send(Kurt2Command.Raw.hardStop().encode());
                    commandsSent++;
                    framesSent.incrementAndGet();
                    synchronized (commandLock) {
                        command = zero();
                        commandIsZero = true;
                    }
                    state = State.RUNNING;
                    LOG.info("Kurt2 on {}: hard stop sent after the fault; re-sending zero speed", bus.name());
                } catch (CanException e) {
                    // the bus is still gone: try again next period
                }
                return;
            }
            Kurt2Command c;
            synchronized (commandLock) {
                if (!commandIsZero && now - lastCommandNanos > TimeUnit.MILLISECONDS.toNanos(COMMAND_TIMEOUT_MS)) {
                    command = zero();
                    commandIsZero = true;
                    timeouts++;
                    LOG.warn("Kurt2 on {}: no command for {} ms, zero speed", bus.name(), COMMAND_TIMEOUT_MS);
                }
                c = command;
            }
            try {
                bus.send(c.encode());
                commandsSent++;
                framesSent.incrementAndGet();
            } catch (CanException e) {
                fault("command send failed", e);
            }
        } catch (RuntimeException e) {
            LOG.error("Kurt2 sender on {} failed: {}", bus.name(), e.toString());
            LOG.debug("stack", e);
        }
    }

    private void fault(String reason, CanException cause) {
        if (state == State.CLOSED) {
            return;
        }
        synchronized (commandLock) {
            command = zero();
            commandIsZero = true;
        }
        if (state != State.FAULT) {
            // The first failure of an outage says why; later ones (a receive that finds the
            // socket's error already taken, EIO) would only blur it.
            lastFault = new Fault(clock.millis(), reason, cause);
            LOG.warn("Kurt2 on {}: {}{}; sending the hard stop", bus.name(), reason,
                    cause == null ? "" : ": " + cause.getMessage());
        }
        state = State.FAULT;
    }

    // ------------------------------------------------------------------ receiving

    private void receiveLoop() {
        while (state != State.CLOSED) {
            CanFrame f;
            try {
                f = bus.receive(50);
            } catch (CanException e) {
                if (state == State.CLOSED) {
                    return;
                }
                fault("receive failed", e);
                sleepQuietly(COMMAND_PERIOD_MS);
                continue;
            }
            if (f != null) {
                received(f);
            }
        }
    }

    /**
     * Stepped mode: receives frames until {@code expected} have come or none came for
     * {@code timeoutMillis} (0: only what is waiting), decoding and integrating each.
     *
     * @return how many frames were received
     * @throws IllegalStateException when the driver runs its own threads
     */
    public int receiveFrames(int expected, int timeoutMillis) {
        requireStepped("receiveFrames");
        int[] n = {0};
        try {
            bus.receive(state == State.CLOSED ? 0 : expected, timeoutMillis, f -> {
                received(f);
                n[0]++;
            });
        } catch (CanException e) {
            fault("receive failed", e);
        }
        return n[0];
    }

    private void received(CanFrame f) {
        lastFrameNanos = clock.nanoTime();
        framesReceived++;
        Kurt2Sensor s;
        try {
            s = Kurt2Protocol.decodeSensor(f);
        } catch (Kurt2ProtocolException e) {
            malformedFrames++;
            LOG.warn("Kurt2 on {}: {}", bus.name(), e.getMessage());
            return;
        }
        if (s != null) {
            accept(s, clock.millis());
        }
    }

    private static void sleepQuietly(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Integrates and records one decoded reading stamped {@code t} (ms), then tells the listeners. */
    private void accept(Kurt2Sensor s, long t) {
        synchronized (this) {
            latest.put(s.getClass(), s);
            switch (s) {
                case Kurt2Sensor.Encoder e -> {
                    odometry.update(e.left(), e.right());
                    encoderLeft += e.left();
                    encoderRight += e.right();
                }
                case Kurt2Sensor.Adc a -> {
                    for (int i = 0; i < 4; i++) {
                        adc[a.bank() * 4 + i] = a.value(i);
                    }
                }
                default -> {
                }
            }
            recording.record(s, t, odometry);
        }
        for (Consumer<Kurt2Sensor> l : listeners) {
            try {
                l.accept(s);
            } catch (RuntimeException e) {
                LOG.warn("Kurt2 on {}: a sensor listener failed: {}", bus.name(), e.toString());
                LOG.debug("stack", e);
            }
        }
    }

    // ------------------------------------------------------------------ state

    /**
     * The trajectories recorded since the last drain, by channel ID (see {@link Kurt2Channels}); the
     * driver starts new ones. The returned trajectories are no longer touched by the driver.
     */
    public synchronized Map<String, GenericTrajectory<Double>> drainTrajectories() {
        return recording.drain();
    }

    /** Whether sensor readings are recorded into trajectories (default on). */
    public synchronized void setRecording(boolean on) {
        recording.setOn(on);
    }

    /** The latest raw value of an ADC channel, or -1 when its frame has not come yet. */
    public synchronized int adc(AdcChannel channel) {
        return adc[channel.number()];
    }

    /** The sums of the encoder tick deltas received so far, left and right. */
    public synchronized long[] encoderTicks() {
        return new long[] {encoderLeft, encoderRight};
    }

    /** The driver's clock (the machine's, or the simulated one it was started with). */
    public Kurt2Clock clock() {
        return clock;
    }

    /** The latest reading of the given kind, or null when none came yet. */
    public synchronized <S extends Kurt2Sensor> S latest(Class<S> kind) {
        return kind.cast(latest.get(kind));
    }

    /** Calls {@code listener} on the receiver thread for every decoded reading. */
    public void addSensorListener(Consumer<Kurt2Sensor> listener) {
        listeners.add(listener);
    }

    /** The odometry pose (x, y in m, θ in rad counter-clockwise). */
    public synchronized Odometry.Pose pose() {
        return odometry.pose();
    }

    /** Sets the odometry pose. */
    public synchronized void setPose(double x, double y, double theta) {
        odometry.reset(x, y, theta);
    }

    public Kurt2Geometry geometry() {
        return geometry;
    }

    public State state() {
        return state;
    }

    /** The fault that last put the driver into FAULT (the first failure of that outage), or null. */
    public Fault lastFault() {
        return lastFault;
    }

    public long framesReceived() {
        return framesReceived;
    }

    /** Frames of the base lost on a full receive queue (the odometry misses their ticks). */
    public long droppedFrames() {
        return bus.droppedFrames();
    }

    public long malformedFrames() {
        return malformedFrames;
    }

    public long commandsSent() {
        return commandsSent;
    }

    /** Every frame the driver sent successfully: the periodic commands and those of {@link #send}. */
    public long framesSent() {
        return framesSent.get();
    }

    /** How often the 0.6 s command timeout dropped the speed to zero. */
    public long commandTimeouts() {
        return timeouts;
    }

    /**
     * Stops the periodic command, sends the hard stop until a send succeeds (at most
     * {@value #CLOSE_DEADLINE_MS} ms) and closes the bus. Idempotent.
     *
     * @throws CanException when no hard stop could be sent before the deadline (the bus is closed anyway)
     */
    @Override
    public void close() throws CanException {
        if (state == State.CLOSED) {
            return;
        }
        state = State.CLOSED;
        if (sender != null) {
            sender.shutdown();
            try {
                sender.awaitTermination(1, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        CanException last = null;
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(CLOSE_DEADLINE_MS);
        boolean sent = false;
        while (!sent && System.nanoTime() < deadline) {
            try {
                bus.send(Kurt2Command.Raw.hardStop().encode());
                sent = true;
            } catch (CanException e) {
                last = e;
                sleepQuietly(COMMAND_PERIOD_MS);
            }
        }
        if (receiver != null) {
            try {
                receiver.join(500);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        bus.close();
        if (!sent) {
            throw new CanException("hard stop on close (no send succeeded in " + CLOSE_DEADLINE_MS + " ms: "
                    + (last == null ? "?" : last.getMessage()) + ")", bus.name(),
                    last == null ? CanException.ENETDOWN : last.errno(),
                    last == null ? "ENETDOWN" : last.errnoName(), "the base may still be moving");
        }
    }
}
