package macs.ofai.robot.kurt2.behaviour;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import macs.ofai.robot.kurt2.Kurt2Command;
import macs.ofai.robot.kurt2.Kurt2Geometry;
import macs.ofai.robot.kurt2.Kurt2Lockstep;
import macs.ofai.robot.kurt2.Kurt2Simulator;
import macs.ofai.robot.kurt2.world.Kurt2Physics;
import macs.ofai.robot.kurt2.world.World;
import org.junit.jupiter.api.Test;

/** The behaviours on the driver against the simulated base, in simulated time over CAN frames. */
class BehaviourRunnerTest {

    private record Rig(Kurt2Lockstep loop, BehaviourRunner runner, List<String> states) {
        /** Runs until the runner is idle again (at most {@code millis}). */
        BehaviourRunner.Application runToEnd(long millis) throws InterruptedException {
            assertTrue(loop.runPaced(0, runner::idle, millis), "the behaviour did not end in " + millis + " ms");
            return runner.lastApplication();
        }
    }

    private static Rig rig(String world) throws Exception {
        Kurt2Lockstep loop = Kurt2Lockstep.inProcess(World.parse(world, "test"), Kurt2Geometry.INDOOR, 1_000_000);
        BehaviourRunner runner = new BehaviourRunner(loop.driver());
        List<String> states = new ArrayList<>();
        loop.every(BehaviourRunner.CONTROL_PERIOD_MS, t -> {
            runner.update();
            String s = runner.activeBehaviour();
            if (states.isEmpty() || !String.valueOf(states.get(states.size() - 1)).equals(String.valueOf(s))) {
                states.add(s);
            }
        });
        return new Rig(loop, runner, states);
    }

    @Test
    void driveForwardGoesItsDistanceAndTheStateNamesIt() throws Exception {
        Rig r = rig("room -2.5 -2.5 2.5 2.5");
        try (Kurt2Lockstep loop = r.loop()) {
            assertNull(r.runner().activeBehaviour(), "idle before");
            r.runner().start(new Behaviour.DriveForward(0.6, 0.3));
            assertEquals("drive-forward", r.runner().activeBehaviour());
            BehaviourRunner.Application a = r.runToEnd(10_000);
            assertEquals(BehaviourRunner.Result.COMPLETED, a.result());
            assertEquals(0.6, a.end().x(), BehaviourRunner.DISTANCE_TOLERANCE + 1e-3, "odometry");
            assertEquals(0.6, loop.simulator().pose().x(), 0.01, "the model moved as far");
            assertEquals(List.of("drive-forward"), r.states().subList(0, 1));
            assertNull(r.runner().activeBehaviour(), "idle after");
            assertEquals(Kurt2Physics.Outcome.FREE, loop.simulator().outcome(a.beginMillis(), a.endMillis()));
            // 0.6 m at 0.3 m/s is 2 s, plus the ramps and coming to rest: well under 4 s of the clock.
            long took = a.endMillis() - a.beginMillis();
            assertTrue(took > 2000 && took < 4000, took + " ms");
        }
    }

    @Test
    void aBumperStopsTheBaseAtOnce() throws Exception {
        // The front of the hull 0.2 m from the east wall.
        Rig r = rig("room -2.5 -2.5 2.5 2.5\nstart 2.08 0 0");
        try (Kurt2Lockstep loop = r.loop()) {
            r.runner().start(new Behaviour.DriveForward(0.6, 0.3));
            BehaviourRunner.Application a = r.runToEnd(10_000);
            assertEquals(BehaviourRunner.Result.SAFETY_STOP, a.result());
            assertEquals(2.28, loop.simulator().pose().x(), 2e-3, "stopped at the wall");
            assertEquals(Kurt2Physics.Outcome.BLOCKED, loop.simulator().outcome(a.beginMillis(), a.endMillis()));
            assertEquals(1, loop.driver().latest(macs.ofai.robot.kurt2.Kurt2Sensor.Bumpers.class).bumpers());
            // The bumper closes as the stall current builds (some 20 ms); the zero speed goes out in
            // the period after the BUMPERC frame that shows it: 100 ms after the stall began, and
            // ever after, the board gets only zero speed.
            loop.run(200);
            long stall = loop.simulator().events().get(0).millis();
            List<Kurt2Simulator.Received> after = loop.simulator().received().stream()
                    .filter(c -> c.timeMillis() > stall + 100).toList();
            assertTrue(!after.isEmpty() && after.stream().allMatch(c -> c.command().equals(Kurt2Command.SpeedCm.of(0, 0))),
                    "commands after the stall: " + after.subList(0, Math.min(5, after.size())));
            long firstZero = loop.simulator().received().stream().filter(c -> c.timeMillis() >= stall)
                    .filter(c -> c.command().equals(Kurt2Command.SpeedCm.of(0, 0))).findFirst().orElseThrow().timeMillis();
            assertTrue(firstZero - stall <= 60, "zero speed " + (firstZero - stall) + " ms after the stall began");
            // Backing off opens the bumper; a turn is then free.
            r.runner().start(new Behaviour.BackOff(0.25, 0.2));
            assertEquals(BehaviourRunner.Result.COMPLETED, r.runToEnd(10_000).result());
            assertEquals(0, loop.driver().latest(macs.ofai.robot.kurt2.Kurt2Sensor.Bumpers.class).bumpers());
            r.runner().start(new Behaviour.Turn(Math.PI / 2, 0.8));
            BehaviourRunner.Application t = r.runToEnd(10_000);
            assertEquals(BehaviourRunner.Result.COMPLETED, t.result());
            assertEquals(Math.PI / 2, t.end().theta() - t.start().theta(), 2 * BehaviourRunner.ANGLE_TOLERANCE);
        }
    }

    @Test
    void backOffStopsOnTheBackBumper() throws Exception {
        Rig r = rig("room -2.5 -2.5 2.5 2.5\nstart -2.18 0 0");
        try (Kurt2Lockstep loop = r.loop()) {
            r.runner().start(new Behaviour.BackOff(0.25, 0.2));
            BehaviourRunner.Application a = r.runToEnd(10_000);
            assertEquals(BehaviourRunner.Result.SAFETY_STOP, a.result());
            assertEquals(-2.28, loop.simulator().pose().x(), 2e-3);
            assertEquals(2, loop.driver().latest(macs.ofai.robot.kurt2.Kurt2Sensor.Bumpers.class).bumpers());
        }
    }

    @Test
    void pushingACartonGoesTheWholeWay() throws Exception {
        Rig r = rig("room -2.5 -2.5 2.5 2.5\nbox c light 0.4 0 0.16 0.16");
        try (Kurt2Lockstep loop = r.loop()) {
            r.runner().start(new Behaviour.DriveForward(0.6, 0.3));
            BehaviourRunner.Application a = r.runToEnd(10_000);
            assertEquals(BehaviourRunner.Result.COMPLETED, a.result());
            assertEquals(Kurt2Physics.Outcome.PUSHED, loop.simulator().outcome(a.beginMillis(), a.endMillis()));
            // The carton's near face was 0.10 m from the hull: it moved by the rest of the 0.6 m.
            assertEquals(0.4 + 0.6 - 0.10, loop.simulator().world().box("c").x(), 0.01);
        }
    }
}
