package macs.ofai.robot.kurt2;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A Kurt2 motor/sensor board on a {@link CanBus}: it answers the control frames (RAW, SPEED,
 * SPEED_CM, reset, gyro commands, SETROTUNIT) and, every 10 ms, moves a kinematic model of the base
 * and sends what the board sends: ENCODER tick deltas of that model, the four ADC frames (infrared
 * and ultrasound distances to the walls of a square room, motor currents, temperature), BUMPERC,
 * DEADRECK, the accumulated encoders (GETSPEED), TILT_COMP, GYRO_MC1 and GETROTUNIT; INFO_1 once a
 * second.
 *
 * <p>The model: each wheel side follows its commanded speed with a bounded acceleration
 * ({@value #ACCELERATION} m/s²); the heading changes by (R − L) / axis · turning adaptation and the
 * base steps (L + R) / 2 along it (skid steer), integrated in 1 ms sub-steps, so the odometry of
 * the encoder ticks matches the model up to tick quantisation. RAW PWM maps linearly to
 * {@value #RAW_FULL_SPEED} m/s at PWM 0; the brake with PWM 1023 stops the side at once. The units
 * of SPEED mode are not documented: the simulator takes them as cm/s, like SPEED_CM. Sensor rates
 * beyond the encoder's documented 10 ms are not public: every sensor frame goes out once per 10 ms
 * cycle, as the firmware's single control loop would send them.
 *
 * <p>Run on a CAN interface with {@link #main(String[])}.
 */
public final class Kurt2Simulator implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(Kurt2Simulator.class);

    /** m/s² each side may accelerate. */
    public static final double ACCELERATION = 2.0;
    /** m/s at RAW PWM 0. */
    public static final double RAW_FULL_SPEED = 1.0;
    /** Half the side of the square room the infrared sensors see, metres. */
    public static final double ROOM_HALF_SIZE = 2.5;
    /** The distance from the base's centre to its hull, where the distance sensors sit. */
    public static final double HULL = 0.22;
    /** Hardware id and firmware version sent in INFO_1. */
    public static final int HARDWARE_ID = 0x4B32;
    public static final int FIRMWARE_VERSION = 0x0107;

    /** A received command and when (ms of the wall clock). */
    public record Received(long timeMillis, Kurt2Command command) {
    }

    private static final double[] IR_DIRECTIONS = {
        Math.PI, -3 * Math.PI / 4, -Math.PI / 2, -Math.PI / 4, Math.PI / 4, Math.PI / 2, 3 * Math.PI / 4};

    private final CanBus bus;
    private final Kurt2Geometry geometry;
    private final ScheduledExecutorService clock;
    private final Thread receiver;
    private final List<Received> received = new ArrayList<>();
    private volatile boolean running = true;

    // model state, guarded by this
    private double targetLeft;
    private double targetRight;
    private double left;
    private double right;
    private double x;
    private double y;
    private double theta;
    private double ticksLeft;   // fractional ticks not yet sent
    private double ticksRight;
    private long accumulatedLeft;
    private long accumulatedRight;
    private double gyroDegrees;
    private double rotationUnitSpeed; // rad/s
    private double rotationUnitAngle;
    private long loopCount;
    private long sendFailures;

    /** Starts the board on {@code bus}; it owns the bus and closes it on {@link #close()}. */
    public Kurt2Simulator(CanBus bus, Kurt2Geometry geometry) throws CanException {
        this.bus = bus;
        this.geometry = geometry;
        // Only the host-to-base frames.
        bus.setFilters(List.of(CanFilter.standard(Kurt2Protocol.ID_CONTROL), CanFilter.standard(Kurt2Protocol.ID_SETROTUNIT)));
        this.clock = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "kurt2-sim-clock-" + bus.name());
            t.setDaemon(true);
            return t;
        });
        this.receiver = new Thread(this::receiveLoop, "kurt2-sim-receiver-" + bus.name());
        this.receiver.setDaemon(true);
        this.receiver.start();
        clock.scheduleAtFixedRate(this::cycle, 10, 10, TimeUnit.MILLISECONDS);
    }

    private void receiveLoop() {
        while (running) {
            try {
                CanFrame f = bus.receive(50);
                if (f != null) {
                    Kurt2Command c = Kurt2Protocol.decodeCommand(f);
                    if (c != null) {
                        apply(c);
                    }
                }
            } catch (Kurt2ProtocolException e) {
                LOG.warn("Kurt2 simulator on {}: {}", bus.name(), e.getMessage());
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

    private synchronized void apply(Kurt2Command c) {
        if (received.size() < 1_000_000) {
            received.add(new Received(System.currentTimeMillis(), c));
        }
        switch (c) {
            case Kurt2Command.SpeedCm s -> {
                targetLeft = s.leftCmPerS() / 100.0;
                targetRight = s.rightCmPerS() / 100.0;
            }
            case Kurt2Command.Speed s -> {
                targetLeft = s.left() / 100.0;
                targetRight = s.right() / 100.0;
            }
            case Kurt2Command.Raw r -> {
                targetLeft = rawSpeed(r.leftDirection(), r.leftPwm());
                targetRight = rawSpeed(r.rightDirection(), r.rightPwm());
                if (r.leftBrake() && r.leftPwm() == Kurt2Command.PWM_STOP) {
                    left = 0;
                    targetLeft = 0;
                }
                if (r.rightBrake() && r.rightPwm() == Kurt2Command.PWM_STOP) {
                    right = 0;
                    targetRight = 0;
                }
            }
            case Kurt2Command.Reset r -> {
                targetLeft = targetRight = left = right = 0;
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

    private void cycle() {
        try {
            List<CanFrame> out;
            synchronized (this) {
                step(0.01);
                out = frames();
            }
            for (CanFrame f : out) {
                try {
                    bus.send(f);
                } catch (CanException e) {
                    sendFailures++;
                }
            }
        } catch (RuntimeException e) {
            LOG.error("Kurt2 simulator on {}: cycle failed: {}", bus.name(), e.toString());
            LOG.debug("stack", e);
        }
    }

    private void step(double dt) {
        int n = 10;
        double h = dt / n;
        double a = ACCELERATION * h;
        for (int i = 0; i < n; i++) {
            left += Math.max(-a, Math.min(a, targetLeft - left));
            right += Math.max(-a, Math.min(a, targetRight - right));
            double dl = left * h;
            double dr = right * h;
            theta += geometry.headingChange(dl, dr);
            double s = (dl + dr) / 2;
            x += s * Math.cos(theta);
            y += s * Math.sin(theta);
            ticksLeft += geometry.ticks(dl);
            ticksRight += geometry.ticks(dr);
        }
        gyroDegrees += Math.toDegrees(geometry.headingChange(left * dt, right * dt));
        rotationUnitAngle += rotationUnitSpeed * dt;
        loopCount++;
    }

    private List<CanFrame> frames() {
        List<CanFrame> out = new ArrayList<>(12);
        int l = (int) Math.round(ticksLeft);
        int r = (int) Math.round(ticksRight);
        ticksLeft -= l;
        ticksRight -= r;
        accumulatedLeft += l;
        accumulatedRight += r;
        out.add(new Kurt2Sensor.Encoder(l, r).encode());
        int[] adc = new int[16];
        for (int k = 0; k < IR_DIRECTIONS.length; k++) {
            double cm = (wallDistance(theta + IR_DIRECTIONS[k]) - HULL) * 100;
            // The conversion formula covers 3.4 cm (raw 800) to 53.4 cm (raw 100); beyond it the raw value is invalid.
            adc[Kurt2Channels.INFRARED_CHANNELS[k]] = cm >= 3.5 && cm <= 53 ? Kurt2Protocol.infraredRaw(cm) : 50;
        }
        double usCm = (wallDistance(theta) - HULL) * 100;
        adc[Kurt2Channels.ULTRASOUND_CHANNEL] = usCm >= 23 && usCm <= 122 ? Kurt2Protocol.ultrasoundRaw(usCm) : 0;
        adc[10] = 32768 >> 4;
        adc[11] = 32768 >> 4;
        adc[12] = (int) Math.round(150 + 900 * Math.abs(left));
        adc[13] = (int) Math.round(150 + 900 * Math.abs(right));
        adc[15] = 620;
        for (int b = 0; b < 4; b++) {
            out.add(new Kurt2Sensor.Adc(b, adc[4 * b], adc[4 * b + 1], adc[4 * b + 2], adc[4 * b + 3]).encode());
        }
        int bumpers = 0;
        if (wallDistance(theta) < HULL + 0.02) {
            bumpers |= 1;
        }
        if (wallDistance(theta + Math.PI) < HULL + 0.02) {
            bumpers |= 2;
        }
        out.add(new Kurt2Sensor.Bumpers(bumpers, 0).encode());
        out.add(new Kurt2Sensor.DeadReckoning(clamp24(Math.round(x * 1000)), clamp24(Math.round(y * 1000)),
                (short) Math.round(Math.IEEEremainder(theta, 2 * Math.PI) * 1000)).encode());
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

    private static int clamp24(long v) {
        return (int) Math.max(-(1 << 23), Math.min((1 << 23) - 1, v));
    }

    /** Distance from the centre to the room's wall along {@code direction}. */
    private double wallDistance(double direction) {
        double c = Math.cos(direction);
        double s = Math.sin(direction);
        double best = Double.POSITIVE_INFINITY;
        if (c > 1e-9) {
            best = Math.min(best, (ROOM_HALF_SIZE - x) / c);
        } else if (c < -1e-9) {
            best = Math.min(best, (-ROOM_HALF_SIZE - x) / c);
        }
        if (s > 1e-9) {
            best = Math.min(best, (ROOM_HALF_SIZE - y) / s);
        } else if (s < -1e-9) {
            best = Math.min(best, (-ROOM_HALF_SIZE - y) / s);
        }
        return Math.max(0, best);
    }

    /** The model's true pose. */
    public synchronized Odometry.Pose pose() {
        return new Odometry.Pose(x, y, theta);
    }

    /** The model's current wheel speeds (m/s), left and right. */
    public synchronized double[] wheelSpeeds() {
        return new double[] {left, right};
    }

    /** The commands received so far (a copy). */
    public synchronized List<Received> received() {
        return List.copyOf(received);
    }

    /** Frames the board could not send (bus down). */
    public synchronized long sendFailures() {
        return sendFailures;
    }

    @Override
    public void close() throws CanException {
        running = false;
        clock.shutdownNow();
        try {
            clock.awaitTermination(1, TimeUnit.SECONDS);
            receiver.join(500);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        bus.close();
    }

    /**
     * Runs the board on a SocketCAN interface until stdin closes or says {@code quit}. The line
     * {@code pose} prints {@code pose <x> <y> <theta>} (the model's true pose).
     * Usage: {@code Kurt2Simulator [--interface vcan0] [--geometry indoor|outdoor] [--seconds N]}.
     */
    public static void main(String[] args) throws Exception {
        String iface = "vcan0";
        String geometry = "indoor";
        double seconds = -1;
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--interface" -> iface = value(args, ++i);
                case "--geometry" -> geometry = value(args, ++i);
                case "--seconds" -> seconds = Double.parseDouble(value(args, ++i));
                default -> {
                    System.err.println("usage: Kurt2Simulator [--interface vcan0] [--geometry indoor|outdoor] [--seconds N]");
                    System.exit(2);
                }
            }
        }
        try (Kurt2Simulator sim = new Kurt2Simulator(SocketCanBus.open(iface), Kurt2Geometry.named(geometry))) {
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

    static String value(String[] args, int i) {
        if (i >= args.length) {
            throw new IllegalArgumentException("option " + args[i - 1] + " needs a value");
        }
        return args[i];
    }
}
