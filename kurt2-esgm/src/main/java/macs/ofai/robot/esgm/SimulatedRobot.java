package macs.ofai.robot.esgm;

import java.util.ArrayList;
import java.util.List;
import java.util.function.BooleanSupplier;

import macs.ofai.robot.kurt2.CanException;
import macs.ofai.robot.kurt2.Kurt2Geometry;
import macs.ofai.robot.kurt2.Kurt2Lockstep;
import macs.ofai.robot.kurt2.Odometry;
import macs.ofai.robot.kurt2.behaviour.BehaviourRunner;
import macs.ofai.robot.kurt2.behaviour.Coverage;
import macs.ofai.robot.kurt2.behaviour.ExplorationPolicy;
import macs.ofai.robot.kurt2.world.Kurt2Physics;
import macs.ofai.robot.kurt2.world.World;

/**
 * The simulated robot in simulated time: the Kurt2 board simulator in a {@link World} and the
 * driver moved in lockstep ({@link Kurt2Lockstep}), the behaviour runner and the exploration
 * policy on the driver, and the robot's ESGM sampling it, every {@value RobotStreams#PERIOD_MS} ms
 * of the simulated clock.
 *
 * <p>How fast it runs: as fast as the host computes it, or {@code speed} times real time, and never
 * more than {@code maxBacklog} frames ahead of the ESGM's readers (a reader that has pulled in the
 * last {@value #READER_QUIET_MS} ms is waited for; without one the robot runs on, and the ESGM
 * keeps its history). Each application is logged with the true pose it began at and, for
 * drive-forward, the simulator's ground truth, for tests and pictures, never for the learning.
 */
public final class SimulatedRobot implements AutoCloseable {
    /** A reader that pulled within this many ms of wall time is waited for. */
    public static final long READER_QUIET_MS = 5000;

    /**
     * One application as it happened: the runner's record, the true pose at its begin, and the
     * simulator's ground truth over it.
     */
    public record Applied(BehaviourRunner.Application application, Odometry.Pose truePose, Kurt2Physics.Outcome truth) {
    }

    private final Kurt2Lockstep loop;
    private final BehaviourRunner runner;
    private final ExplorationPolicy policy;
    private final RobotEsgm esgm;
    private final List<Applied> applied = new ArrayList<>();
    private Odometry.Pose poseAtBegin;
    private long maxBacklog = Long.MAX_VALUE;

    private SimulatedRobot(Kurt2Lockstep loop, long seed, int history) {
        this.loop = loop;
        loop.driver().setRecording(false);
        this.runner = new BehaviourRunner(loop.driver());
        this.policy = new ExplorationPolicy(runner, ExplorationPolicy.Settings.DEFAULT, seed);
        this.esgm = new RobotEsgm(loop.driver(), runner, history, loop.simulator()::camera);
        runner.addListener(a -> {
            synchronized (applied) {
                applied.add(new Applied(a, poseAtBegin, loop.simulator().outcome(a.beginMillis(), a.endMillis())));
            }
        });
        loop.every(BehaviourRunner.CONTROL_PERIOD_MS, t -> {
            boolean idle = runner.idle();
            runner.update();
            policy.update();
            if (idle && !runner.idle()) {
                poseAtBegin = loop.simulator().pose();
            }
        });
        loop.every(RobotStreams.PERIOD_MS, this::sample);
    }

    private void sample(long t) {
        esgm.sample(t);
        while (esgm.backlog(READER_QUIET_MS) > maxBacklog) {
            try {
                Thread.sleep(5);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }

    /**
     * The robot on an in-process CAN bus; the clock's stamps start at {@code originMillis}.
     *
     * @param seed    the exploration's
     * @param history frames the ESGM holds per stream
     */
    public static SimulatedRobot inProcess(World world, long seed, int history, long originMillis) throws CanException {
        return new SimulatedRobot(Kurt2Lockstep.inProcess(world, Kurt2Geometry.INDOOR, originMillis), seed, history);
    }

    /** The robot with board and driver on two sockets of the SocketCAN interface {@code interfaceName}. */
    public static SimulatedRobot onInterface(String interfaceName, World world, long seed, int history, long originMillis)
            throws CanException {
        return new SimulatedRobot(Kurt2Lockstep.onInterface(interfaceName, world, Kurt2Geometry.INDOOR, originMillis), seed,
                history);
    }

    /** At most {@code frames} frames ahead of the ESGM's readers. */
    public SimulatedRobot maxBacklog(long frames) {
        this.maxBacklog = frames;
        return this;
    }

    /**
     * Runs until {@code done} holds or {@code maxMillis} of simulated time have passed, at
     * {@code speed} times real time (0: as fast as possible).
     *
     * @return whether {@code done} held
     */
    public boolean run(BooleanSupplier done, long maxMillis, double speed) throws InterruptedException {
        return loop.runPaced(speed, done, maxMillis);
    }

    /** Runs on for {@code millis} of simulated time. */
    public void runFor(long millis, double speed) throws InterruptedException {
        long end = loop.clock().millis() + millis;
        loop.runPaced(speed, () -> loop.clock().millis() >= end, millis + Kurt2Lockstep.PERIOD_MS);
    }

    /** The applications that ended so far (a copy). */
    public List<Applied> applied() {
        synchronized (applied) {
            return List.copyOf(applied);
        }
    }

    /** How many applications of {@code behaviour} ended so far. */
    public long applied(String behaviour) {
        synchronized (applied) {
            return applied.stream().filter(a -> a.application().behaviour().name().equals(behaviour)).count();
        }
    }

    /** Where the drive-forward applications so far began, by true pose (a copy). */
    public Coverage driveCoverage() {
        synchronized (applied) {
            Coverage c = new Coverage();
            for (Applied a : applied) {
                if (a.application().behaviour() instanceof macs.ofai.robot.kurt2.behaviour.Behaviour.DriveForward
                        && a.truePose() != null) {
                    c.add(a.truePose().x(), a.truePose().y());
                }
            }
            return c;
        }
    }

    public RobotEsgm esgm() {
        return esgm;
    }

    public Kurt2Lockstep loop() {
        return loop;
    }

    public BehaviourRunner runner() {
        return runner;
    }

    public ExplorationPolicy policy() {
        return policy;
    }

    /** Stops the base (hard stop) and the simulator. */
    @Override
    public void close() throws CanException {
        loop.close();
    }
}
