package macs.ofai.robot.kurt2;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;

import macs.ofai.learning.command.CommandLine;
import macs.ofai.robot.kurt2.world.Kurt2Body;
import macs.ofai.robot.kurt2.world.Kurt2Physics;
import macs.ofai.robot.kurt2.world.World;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A Kurt2 motor/sensor board on a {@link CanBus}, driving a model of the base in a {@link World}:
 * it answers the control frames (RAW, SPEED, SPEED_CM, reset, gyro commands, SETROTUNIT) and, every
 * 10 ms, moves the model ({@link Kurt2Physics}: walls, obstacles and heavy boxes stop it, light boxes
 * are pushed) and sends what the board sends: ENCODER tick deltas of the model, the four ADC frames
 * (infrared and ultrasound from ray casts from the sensors' places on the hull, {@link Kurt2Body};
 * motor currents; tilt and temperature), BUMPERC from contact, DEADRECK, the accumulated encoders
 * (GETSPEED), TILT_COMP, GYRO_MC1 and GETROTUNIT; INFO_1 once a second.
 *
 * <p>Sensor readings as the board would report them: an infrared sensor (Sharp GP2D12) with
 * nothing within its reach (53.4 cm, raw 100) reads raw {@value #IR_NOTHING}, closer than 3.4 cm
 * (raw 800) it reads 800; the ultrasound reads raw {@value #ULTRASOUND_NOTHING} when no echo comes
 * from within 122.6 cm (raw 1000) and 100 (23 cm) for anything nearer than that.
 *
 * <p>Assumptions where the protocol notes are silent: SPEED mode is taken as cm/s, like SPEED_CM;
 * RAW PWM maps linearly to {@value #RAW_FULL_SPEED} m/s at PWM 0, and the brake with PWM 1023
 * stops the side at once; every sensor frame goes out once per 10 ms cycle, as the firmware's
 * single control loop would send them; the board temperature and compass are constant; dead
 * reckoning is sent in mm and mrad.
 *
 * <p>Two ways to run, as the driver ({@link Kurt2}): with threads of its own on the machine's clock
 * (the constructors), or {@link #stepped} without threads, moved by a {@link Kurt2Lockstep}. Run on
 * a CAN interface with {@link #main(String[])}.
 */
public final class Kurt2Simulator implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(Kurt2Simulator.class);

    /** m/s at RAW PWM 0. */
    public static final double RAW_FULL_SPEED = 1.0;
    /** Half the side of the empty square room the simulator uses without a world file, metres. */
    public static final double ROOM_HALF_SIZE = 2.5;
    /** Hardware id and firmware version sent in INFO_1. */
    public static final int HARDWARE_ID = 0x4B32;
    public static final int FIRMWARE_VERSION = 0x0107;
    /** The raw infrared reading with nothing in reach. */
    public static final int IR_NOTHING = 50;
    /** The raw ultrasound reading with no echo in reach. */
    public static final int ULTRASOUND_NOTHING = 1023;
    /** The frames the board sends in one cycle without INFO_1. */
    public static final int FRAMES_PER_CYCLE = 11;

    /** A received command and when (ms of the simulator's clock). */
    public record Received(long timeMillis, Kurt2Command command) {
    }

    private final CanBus bus;
    private final Kurt2Physics physics;
    private final Kurt2Clock clock;
    /** Null when stepped. */
    private final ScheduledExecutorService cycler;
    /** Null when stepped. */
    private final Thread receiver;
    private final List<Received> received = new ArrayList<>();
    private volatile boolean running = true;

    // board state beyond the model, guarded by this
    private long accumulatedLeft;
    private long accumulatedRight;
    private double gyroDegrees;
    private double rotationUnitSpeed; // rad/s
    private double rotationUnitAngle;
    private long loopCount;
    private long sendFailures;
    private long framesSent;

    /** The board in the empty square room ({@link #ROOM_HALF_SIZE}), on its own threads; it owns the bus. */
    public Kurt2Simulator(CanBus bus, Kurt2Geometry geometry) throws CanException {
        this(bus, geometry, World.emptyRoom(ROOM_HALF_SIZE));
    }

    /** The board in {@code world}, on its own threads and the machine's clock; it owns the bus. */
    public Kurt2Simulator(CanBus bus, Kurt2Geometry geometry, World world) throws CanException {
        this(bus, geometry, world, Kurt2Clock.SYSTEM, true);
    }

    /**
     * The board in {@code world} without threads: the caller receives the host's frames with
     * {@link #receiveCommands} and calls {@link #cycle()} every 10 ms of {@code clock}.
     */
    public static Kurt2Simulator stepped(CanBus bus, Kurt2Geometry geometry, World world, Kurt2Clock clock)
            throws CanException {
        return new Kurt2Simulator(bus, geometry, world, clock, false);
    }

    private Kurt2Simulator(CanBus bus, Kurt2Geometry geometry, World world, Kurt2Clock clock, boolean threads)
            throws CanException {
        this.bus = bus;
        this.physics = new Kurt2Physics(world, geometry);
        this.clock = clock;
        // Only the host-to-base frames.
        bus.setFilters(List.of(CanFilter.standard(Kurt2Protocol.ID_CONTROL), CanFilter.standard(Kurt2Protocol.ID_SETROTUNIT)));
        if (!threads) {
            this.cycler = null;
            this.receiver = null;
            return;
        }
        this.cycler = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "kurt2-sim-clock-" + bus.name());
            t.setDaemon(true);
            return t;
        });
        this.receiver = new Thread(this::receiveLoop, "kurt2-sim-receiver-" + bus.name());
        this.receiver.setDaemon(true);
        this.receiver.start();
        cycler.scheduleAtFixedRate(this::cycleQuietly, 10, 10, TimeUnit.MILLISECONDS);
    }

    private void receiveLoop() {
        while (running) {
            try {
                CanFrame f = bus.receive(50);
                if (f != null) {
                    received(f);
                }
            } catch (CanException e) {
                if (!running) {
                    return;
                }
                try {
                    Thread.sleep(10);
                } catch (InterruptedException ie) {
                    return;
                }
            }
        }
    }

    /**
     * Stepped mode: receives the host's frames until {@code expected} have come or none came for
     * {@code timeoutMillis} (0: only what is waiting), applying each.
     *
     * @return how many frames were received
     * @throws IllegalStateException when the simulator runs its own threads
     */
    public int receiveCommands(int expected, int timeoutMillis) {
        requireStepped("receiveCommands");
        int[] n = {0};
        try {
            bus.receive(expected, timeoutMillis, f -> {
                received(f);
                n[0]++;
            });
        } catch (CanException e) {
            LOG.warn("Kurt2 simulator on {}: {}", bus.name(), e.getMessage());
        }
        return n[0];
    }

    private void requireStepped(String what) {
        if (cycler != null) {
            throw new IllegalStateException(what + ": the simulator on " + bus.name() + " runs its own threads");
        }
    }

    private void received(CanFrame f) {
        try {
            Kurt2Command c = Kurt2Protocol.decodeCommand(f);
            if (c != null) {
                apply(c);
            }
        } catch (Kurt2ProtocolException e) {
            LOG.warn("Kurt2 simulator on {}: {}", bus.name(), e.getMessage());
        }
    }

    private synchronized void apply(Kurt2Command c) {
        if (received.size() < 1_000_000) {
            received.add(new Received(clock.millis(), c));
        }
        switch (c) {
            case Kurt2Command.SpeedCm s -> physics.command(s.leftCmPerS() / 100.0, s.rightCmPerS() / 100.0);
            case Kurt2Command.Speed s -> physics.command(s.left() / 100.0, s.right() / 100.0);
            case Kurt2Command.Raw r -> {
                physics.command(rawSpeed(r.leftDirection(), r.leftPwm()), rawSpeed(r.rightDirection(), r.rightPwm()));
                if (r.leftBrake() && r.leftPwm() == Kurt2Command.PWM_STOP) {
                    physics.brake(true);
                }
                if (r.rightBrake() && r.rightPwm() == Kurt2Command.PWM_STOP) {
                    physics.brake(false);
                }
            }
            case Kurt2Command.Reset r -> {
                physics.reset();
                accumulatedLeft = accumulatedRight = 0;
                gyroDegrees = 0;
                rotationUnitSpeed = 0;
                loopCount = 0;
            }
            case Kurt2Command.GyroCalibrate g -> gyroDegrees = 0;
            case Kurt2Command.GyroReset g -> gyroDegrees = 0;
            case Kurt2Command.SetRotationUnit s -> rotationUnitSpeed = s.ticks() * 20.0 / 10240.0 * 2 * Math.PI;
            case Kurt2Command.FloatCommand f -> {
                // Float-form parameters of the firmware are not documented; recorded only.
            }
        }
    }

    private static double rawSpeed(int direction, int pwm) {
        return (direction == 0 ? 1 : -1) * (Kurt2Command.PWM_STOP - pwm) / (double) Kurt2Command.PWM_STOP * RAW_FULL_SPEED;
    }

    private void cycleQuietly() {
        try {
            cycle();
        } catch (RuntimeException e) {
            LOG.error("Kurt2 simulator on {}: cycle failed: {}", bus.name(), e.toString());
            LOG.debug("stack", e);
        }
    }

    /**
     * One 10 ms cycle of the board: the model moves on, and every sensor frame goes out. Called by
     * the simulator's own clock thread, or by the caller in stepped mode.
     *
     * @return the number of frames sent
     */
    public int cycle() {
        List<CanFrame> out;
        synchronized (this) {
            double before = physics.theta();
            physics.step(0.01, clock.millis());
            gyroDegrees += Math.toDegrees(physics.theta() - before);
            rotationUnitAngle += rotationUnitSpeed * 0.01;
            loopCount++;
            out = frames();
        }
        int sent = 0;
        for (CanFrame f : out) {
            try {
                bus.send(f);
                sent++;
            } catch (CanException e) {
                synchronized (this) {
                    sendFailures++;
                }
            }
        }
        synchronized (this) {
            framesSent += sent;
        }
        return sent;
    }

    private List<CanFrame> frames() {
        List<CanFrame> out = new ArrayList<>(FRAMES_PER_CYCLE + 1);
        int[] ticks = physics.takeTicks();
        accumulatedLeft += ticks[0];
        accumulatedRight += ticks[1];
        out.add(new Kurt2Sensor.Encoder(ticks[0], ticks[1]).encode());
        int[] adc = new int[16];
        for (Kurt2Body.Mount m : Kurt2Body.SENSORS) {
            double cm = physics.range(m) * 100;
            adc[m.channel().number()] = m.channel() == AdcChannel.ULTRASOUND_FRONT ? ultrasoundRaw(cm) : infraredRaw(cm);
        }
        adc[AdcChannel.TILT1.number()] = 32768 >> 4;
        adc[AdcChannel.TILT2.number()] = 32768 >> 4;
        double[] current = physics.currents();
        adc[AdcChannel.CURRENT_LEFT.number()] = (int) Math.round(current[0]);
        adc[AdcChannel.CURRENT_RIGHT.number()] = (int) Math.round(current[1]);
        adc[AdcChannel.TEMPERATURE.number()] = 620;
        for (int b = 0; b < 4; b++) {
            out.add(new Kurt2Sensor.Adc(b, adc[4 * b], adc[4 * b + 1], adc[4 * b + 2], adc[4 * b + 3]).encode());
        }
        out.add(new Kurt2Sensor.Bumpers(physics.bumpers(), 0).encode());
        out.add(new Kurt2Sensor.DeadReckoning(clamp24(Math.round(physics.x() * 1000)), clamp24(Math.round(physics.y() * 1000)),
                (short) Math.round(Math.IEEEremainder(physics.theta(), 2 * Math.PI) * 1000)).encode());
        out.add(new Kurt2Sensor.AccumulatedEncoders((int) accumulatedLeft, (int) accumulatedRight).encode());
        out.add(new Kurt2Sensor.Tilt(32768, 32768, 0).encode());
        out.add(new Kurt2Sensor.Gyro(1, (int) Math.max(Integer.MIN_VALUE, Math.min(Integer.MAX_VALUE,
                Math.round(gyroDegrees * Kurt2Protocol.GYRO_RAW_PER_DEGREE))), 1000).encode());
        int ru = (int) Math.round(Math.IEEEremainder(rotationUnitAngle, 2 * Math.PI) * 10240 / (2 * Math.PI));
        out.add(new Kurt2Sensor.RotationUnit(0, Math.max(Short.MIN_VALUE, Math.min(Short.MAX_VALUE, ru))).encode());
        if (loopCount % 100 == 1) {
            out.add(new Kurt2Sensor.Info(HARDWARE_ID, FIRMWARE_VERSION, loopCount).encode());
        }
        return out;
    }

    /** The raw reading of a Sharp GP2D12 at {@code cm}: {@link #IR_NOTHING} beyond its reach, 800 nearer than 3.4 cm. */
    static int infraredRaw(double cm) {
        if (cm > Kurt2Protocol.infraredCm(100)) {
            return IR_NOTHING;
        }
        return Math.min(800, Kurt2Protocol.infraredRaw(Math.max(cm, Kurt2Protocol.infraredCm(800))));
    }

    /** The raw ultrasound reading at {@code cm}: {@link #ULTRASOUND_NOTHING} beyond 122.6 cm, 100 nearer than 23 cm. */
    static int ultrasoundRaw(double cm) {
        if (cm > Kurt2Protocol.ultrasoundCm(1000)) {
            return ULTRASOUND_NOTHING;
        }
        return Math.max(100, Kurt2Protocol.ultrasoundRaw(cm));
    }

    private static int clamp24(long v) {
        return (int) Math.max(-(1 << 23), Math.min((1 << 23) - 1, v));
    }

    /** The model's true pose. */
    public synchronized Odometry.Pose pose() {
        return new Odometry.Pose(physics.x(), physics.y(), physics.theta());
    }

    /** What the camera on the base sees now ({@link macs.ofai.robot.kurt2.world.Kurt2Camera}). */
    public synchronized macs.ofai.learning.data.types.ColorBlob camera() {
        return macs.ofai.robot.kurt2.world.Kurt2Camera.see(physics.world(), physics.x(), physics.y(), physics.theta());
    }

    /** The model's current wheel speeds (m/s), left and right. */
    public synchronized double[] wheelSpeeds() {
        return physics.wheelSpeeds();
    }

    /** The ground truth of an interval of the simulator's clock ({@link Kurt2Physics#outcome}). */
    public synchronized Kurt2Physics.Outcome outcome(long fromMillis, long toMillis) {
        return physics.outcome(fromMillis, toMillis);
    }

    /** What happened in the world so far: stalls, pushes, boxes put back (a copy). */
    public synchronized List<Kurt2Physics.Event> events() {
        return physics.events();
    }

    /** The world as it is now (boxes where they stand): read it only while the simulator is stepped or stopped. */
    public World world() {
        return physics.world();
    }

    /** The simulator's clock. */
    public Kurt2Clock clock() {
        return clock;
    }

    /** The commands received so far (a copy). */
    public synchronized List<Received> received() {
        return List.copyOf(received);
    }

    /** Frames the board could not send (bus down). */
    public synchronized long sendFailures() {
        return sendFailures;
    }

    /** Frames the board sent. */
    public synchronized long framesSent() {
        return framesSent;
    }

    @Override
    public void close() throws CanException {
        running = false;
        if (cycler != null) {
            cycler.shutdownNow();
            try {
                cycler.awaitTermination(1, TimeUnit.SECONDS);
                receiver.join(500);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        bus.close();
    }

    /**
     * Runs the board on a SocketCAN interface until stdin closes or says {@code quit}. The line
     * {@code pose} prints {@code pose <x> <y> <theta>} (the model's true pose).
     * Usage: {@code Kurt2Simulator [--interface vcan0] [--geometry indoor|outdoor] [--world FILE] [--seconds N]}.
     */
    public static void main(String[] args) throws Exception {
        CommandLine command = new CommandLine("Kurt2Simulator", List.of(
                CommandLine.Option.value("--interface", "IF", "the SocketCAN interface it answers on (default vcan0)"),
                CommandLine.Option.value("--geometry", "indoor|outdoor", "indoor|outdoor", "the base's wheels (default indoor)"),
                CommandLine.Option.value("--world", "FILE", "the world (default an empty room)"),
                CommandLine.Option.value("--seconds", "N", "[0-9]+(\\.[0-9]*)?",
                        "print the pose after N seconds and exit (default: answer pose/quit on standard input)")),
                List.of());
        String usage = command.usage("usage: ", "       ") + "\n" + CommandLine.help(List.of(command));
        CommandLine.Parsed p = command.parseOrExit(args, usage);
        String iface = p.value("--interface").orElse("vcan0");
        String geometry = p.value("--geometry").orElse("indoor");
        World world = p.has("--world") ? World.read(Path.of(p.value("--world").orElseThrow())) : World.emptyRoom(ROOM_HALF_SIZE);
        double seconds = Double.parseDouble(p.value("--seconds").orElse("-1"));
        try (Kurt2Simulator sim = new Kurt2Simulator(SocketCanBus.open(iface), Kurt2Geometry.named(geometry), world)) {
            System.out.println("ready " + iface);
            System.out.flush();
            if (seconds >= 0) {
                Thread.sleep((long) (seconds * 1000));
                print(sim);
                return;
            }
            BufferedReader in = new BufferedReader(new InputStreamReader(System.in, StandardCharsets.UTF_8));
            for (String line; (line = in.readLine()) != null; ) {
                switch (line.trim()) {
                    case "pose" -> print(sim);
                    case "quit" -> {
                        return;
                    }
                    default -> System.out.println("error unknown command '" + line.trim() + "' (pose, quit)");
                }
                System.out.flush();
            }
        }
    }

    private static void print(Kurt2Simulator sim) {
        Odometry.Pose p = sim.pose();
        System.out.println(String.format(Locale.ROOT, "pose %.6f %.6f %.6f", p.x(), p.y(), p.theta()));
        System.out.flush();
    }

}
