package macs.ofai.robot.kurt2;

import java.util.ArrayList;
import java.util.List;
import java.util.function.BooleanSupplier;
import java.util.function.LongConsumer;

import macs.ofai.robot.kurt2.world.World;

/**
 * The simulated base and its driver moved together in simulated time: every step advances a
 * {@link SimulatedClock} by {@value #PERIOD_MS} ms, runs one cycle of the {@link Kurt2Simulator}
 * (the model moves, the board's frames go out), lets the {@link Kurt2} driver receive exactly those
 * frames, runs the tasks that are due (a behaviour runner, an ESGM's sampling), lets the driver do
 * its period's work (the command goes out) and lets the board receive exactly what the driver sent.
 *
 * <p>Why this is faithful: the driver's timing rules (the command every 10 ms, the 0.6 s timeout,
 * the 5 s silence) and the board's 10 ms loop are all read off the one clock, so every frame is
 * where it would be on the wire, only the waiting is gone. The host computes a step in tens of
 * microseconds, so the robot runs hundreds of times faster than real time, or at a chosen speed
 * ({@link #runPaced}). Over the in-process bus frames arrive at once; over a kernel interface
 * (vcan0) each side waits up to {@code receiveTimeoutMillis} for the frames it knows were sent.
 *
 * <p>One thread steps the loop; the driver and the simulator are then never touched by another.
 */
public final class Kurt2Lockstep implements AutoCloseable {
    /** The step: the board's cycle and the driver's command period. */
    public static final long PERIOD_MS = 10;

    private record Task(long periodMillis, LongConsumer action) {
    }

    private final SimulatedClock clock;
    private final Kurt2Simulator simulator;
    private final Kurt2 driver;
    private final int receiveTimeoutMillis;
    private final List<Task> tasks = new ArrayList<>();
    private long steps;
    private long lostFrames;

    private Kurt2Lockstep(SimulatedClock clock, Kurt2Simulator simulator, Kurt2 driver, int receiveTimeoutMillis) {
        this.clock = clock;
        this.simulator = simulator;
        this.driver = driver;
        this.receiveTimeoutMillis = receiveTimeoutMillis;
    }

    /**
     * The simulator in {@code world} and the driver on an in-process bus, on a clock whose stamps
     * start at {@code originMillis}.
     */
    public static Kurt2Lockstep inProcess(World world, Kurt2Geometry geometry, long originMillis) throws CanException {
        InProcessCanNetwork net = new InProcessCanNetwork("sim0");
        SimulatedClock clock = new SimulatedClock(originMillis);
        return new Kurt2Lockstep(clock, Kurt2Simulator.stepped(net.open(), geometry, world, clock),
                Kurt2.stepped(net.open(), geometry, clock), 0);
    }

    /**
     * The simulator and the driver each on a socket of the SocketCAN interface {@code interfaceName}
     * (vcan0), so that every frame crosses the kernel, on a clock whose stamps start at
     * {@code originMillis}.
     *
     * @throws CanException when a socket cannot be opened
     */
    public static Kurt2Lockstep onInterface(String interfaceName, World world, Kurt2Geometry geometry, long originMillis)
            throws CanException {
        SimulatedClock clock = new SimulatedClock(originMillis);
        Kurt2Simulator sim = Kurt2Simulator.stepped(SocketCanBus.open(interfaceName), geometry, world, clock);
        try {
            return new Kurt2Lockstep(clock, sim, Kurt2.stepped(SocketCanBus.open(interfaceName, Kurt2.RECEIVE_BUFFER_BYTES),
                    geometry, clock), 1000);
        } catch (CanException | RuntimeException e) {
            sim.close();
            throw e;
        }
    }

    /**
     * Runs {@code action} with the clock's stamp every {@code periodMillis} (a multiple of
     * {@value #PERIOD_MS}), after the driver has received the step's frames and before it sends.
     *
     * @throws IllegalArgumentException when the period is not a positive multiple of the step
     */
    public Kurt2Lockstep every(long periodMillis, LongConsumer action) {
        if (periodMillis <= 0 || periodMillis % PERIOD_MS != 0) {
            throw new IllegalArgumentException("a task period must be a positive multiple of " + PERIOD_MS + " ms, not "
                    + periodMillis);
        }
        tasks.add(new Task(periodMillis, action));
        return this;
    }

    /** One step of {@value #PERIOD_MS} ms. */
    public void step() {
        clock.advance(PERIOD_MS);
        steps++;
        int sent = simulator.cycle();
        lostFrames += sent - driver.receiveFrames(sent, receiveTimeoutMillis);
        long now = clock.millis();
        long elapsed = steps * PERIOD_MS;
        for (Task t : tasks) {
            if (elapsed % t.periodMillis() == 0) {
                t.action().accept(now);
            }
        }
        long before = driver.framesSent();
        driver.sendPeriod();
        int commands = (int) (driver.framesSent() - before);
        lostFrames += commands - simulator.receiveCommands(commands, receiveTimeoutMillis);
    }

    /** Steps for {@code millis} of simulated time. */
    public void run(long millis) {
        for (long t = 0; t < millis; t += PERIOD_MS) {
            step();
        }
    }

    /**
     * Steps until {@code done} holds (checked after every step) or {@code maxMillis} of simulated
     * time have passed; at {@code speed} times real time (0 or less: as fast as the host can).
     *
     * @return whether {@code done} held
     */
    public boolean runPaced(double speed, BooleanSupplier done, long maxMillis) throws InterruptedException {
        long wall0 = System.nanoTime();
        long sim0 = clock.nanoTime();
        long limit = maxMillis >= Long.MAX_VALUE / 1_000_000L ? Long.MAX_VALUE : maxMillis * 1_000_000L;
        while (clock.nanoTime() - sim0 < limit) {
            step();
            if (done.getAsBoolean()) {
                return true;
            }
            if (speed > 0) {
                long ahead = (long) ((clock.nanoTime() - sim0) / speed) - (System.nanoTime() - wall0);
                if (ahead > 1_000_000L) {
                    Thread.sleep(ahead / 1_000_000L, (int) (ahead % 1_000_000L));
                }
            }
            if (Thread.currentThread().isInterrupted()) {
                throw new InterruptedException("the lockstep loop was interrupted");
            }
        }
        return false;
    }

    public SimulatedClock clock() {
        return clock;
    }

    public Kurt2Simulator simulator() {
        return simulator;
    }

    public Kurt2 driver() {
        return driver;
    }

    /** Steps taken. */
    public long steps() {
        return steps;
    }

    /** Frames one side sent that the other did not receive within the timeout (0 on a healthy bus). */
    public long lostFrames() {
        return lostFrames;
    }

    /** Closes the driver (hard stop) and the simulator. */
    @Override
    public void close() throws CanException {
        try {
            driver.close();
        } finally {
            simulator.close();
        }
    }
}
