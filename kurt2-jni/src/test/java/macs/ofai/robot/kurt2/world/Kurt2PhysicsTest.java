package macs.ofai.robot.kurt2.world;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import macs.ofai.robot.kurt2.AdcChannel;
import macs.ofai.robot.kurt2.Kurt2Geometry;
import org.junit.jupiter.api.Test;

/** The base in a world: sensor ranges, the stall against a wall, pushing a light box, a heavy one. */
class Kurt2PhysicsTest {
    private static final double DT = 0.01;

    private static Kurt2Body.Mount mount(AdcChannel c) {
        return Kurt2Body.SENSORS.stream().filter(m -> m.channel() == c).findFirst().orElseThrow();
    }

    /** Steps {@code seconds}; the stamps are the model's ms from 0. */
    private static long run(Kurt2Physics p, long t0, double seconds) {
        long t = t0;
        for (int i = 0; i < Math.round(seconds / DT); i++) {
            t += 10;
            p.step(DT, t);
        }
        return t;
    }

    @Test
    void sensorsMeasureFromTheirPlacesOnTheHull() {
        Kurt2Physics p = new Kurt2Physics(World.parse("room -2.5 -2.5 2.5 2.5\nstart 2 0 0", "room"), Kurt2Geometry.INDOOR);
        // The ultrasound at the front (2.22, 0) facing the east wall at 2.5: 0.28 m straight ahead.
        assertEquals(0.28, p.range(mount(AdcChannel.ULTRASOUND_FRONT)), 1e-12);
        // The left-front infrared at the hull's corner (2.22, 0.17) looking 10° left: 0.28 / cos 10°.
        assertEquals(0.28 / Math.cos(Math.toRadians(10)), p.range(mount(AdcChannel.IR_LEFT_FRONT)), 1e-12);
        assertEquals(0.28 / Math.cos(Math.toRadians(10)), p.range(mount(AdcChannel.IR_RIGHT_FRONT)), 1e-12);
        // The left one at (2, 0.17) looking north: 2.33 m, beyond its 0.8 m: nothing.
        assertEquals(Double.POSITIVE_INFINITY, p.range(mount(AdcChannel.IR_LEFT)));
        // The back one at (1.78, 0) looking west: 4.28 m: nothing.
        assertEquals(Double.POSITIVE_INFINITY, p.range(mount(AdcChannel.IR_BACK)));
        // Facing north at (0, 2): the central ray of the ultrasound cone meets the north wall after
        // 0.28 m, the others later.
        Kurt2Physics q = new Kurt2Physics(World.parse("room -2.5 -2.5 2.5 2.5\nstart 0 2 90", "room"), Kurt2Geometry.INDOOR);
        assertEquals(0.28, q.range(mount(AdcChannel.ULTRASOUND_FRONT)), 1e-12);
        // A narrow carton ahead on the left (x 0.62..0.78, y 0.17..0.33): the cone's outermost ray,
        // from (0.22, 0) at 20°, reaches y = 0.17 at x = 0.22 + 0.17 / tan 20° = 0.687, on the
        // carton's near side; the inner rays meet it later.
        Kurt2Physics r = new Kurt2Physics(World.parse("room -2.5 -2.5 2.5 2.5\nbox c light 0.7 0.25 0.16 0.16\nstart 0 0 0",
                "room"), Kurt2Geometry.INDOOR);
        assertEquals(0.17 / Math.sin(Math.toRadians(20)), r.range(mount(AdcChannel.ULTRASOUND_FRONT)), 1e-9);
        // The left corner (0.22, 0.17) at 10°: at the carton's face x = 0.62, y = 0.17 + 0.40 tan 10° = 0.24.
        assertEquals(0.40 / Math.cos(Math.toRadians(10)), r.range(mount(AdcChannel.IR_LEFT_FRONT)), 1e-9);
        assertEquals(Double.POSITIVE_INFINITY, r.range(mount(AdcChannel.IR_RIGHT_FRONT)), "the wall is 2.28 m away");
    }

    @Test
    void aBlockedBaseStallsEncodersStopCurrentsRiseBumperCloses() {
        // Front of the hull 5 cm from the east wall.
        Kurt2Physics p = new Kurt2Physics(World.parse("room -2.5 -2.5 2.5 2.5\nstart 2.23 0 0", "room"), Kurt2Geometry.INDOOR);
        p.command(0.2, 0.2);
        long t = run(p, 0, 0.2);
        // 0.1 s accelerating (1 cm), then 0.1 s at 0.2 m/s (2 cm): 3 cm travelled, not yet there.
        assertEquals(2.26, p.x(), 1e-3);
        assertEquals(0, p.bumpers());
        // The current follows 150 + 900 v with a 0.05 s lag: the ramp's lag of 1800 mA/s * tau * (1 - e^-2)
        // at its end, decayed by e^-2 over the next 0.1 s.
        double lag = 1800 * 0.05 * (1 - Math.exp(-2)) * Math.exp(-2);
        assertEquals(150 + 900 * 0.2 - lag, p.currents()[0], 1, "running current at 0.2 m/s");
        t = run(p, t, 0.3);
        // Stopped where the hull meets the wall: x = 2.5 - 0.22.
        assertEquals(2.28, p.x(), 1e-3);
        assertTrue(p.stalling());
        p.takeTicks();
        t = run(p, t, 0.2);
        assertEquals(List.of(0, 0), List.of(p.takeTicks()[0], p.takeTicks()[1]), "the encoders stop");
        assertEquals(0, p.wheelSpeeds()[0], 0.003, "the wheels stand still");
        // From 330 mA towards 3000 with tau 0.05 s: after 0.2 s and more, above 2900 mA.
        assertTrue(p.currents()[0] > 2900 && p.currents()[1] > 2900, "stall currents " + p.currents()[0]);
        assertEquals(1, p.bumpers(), "front bumper");
        assertEquals(1, p.events().size());
        assertEquals(Kurt2Physics.EventKind.STALL, p.events().get(0).kind());
        assertEquals("wall east", p.events().get(0).what());
        long stall = p.events().get(0).millis();
        // Contact after 0.1 s (1 cm) + 0.04 m at 0.2 m/s = 0.3 s, give or take a step.
        assertEquals(300, stall, 20);
        assertEquals(Kurt2Physics.Outcome.BLOCKED, p.outcome(0, t));
        assertEquals(Kurt2Physics.Outcome.FREE, p.outcome(0, stall - 10));
        // Commanded to stop: the current falls back to idle, the bumper stays pressed against the wall.
        p.command(0, 0);
        t = run(p, t, 0.5);
        assertEquals(Kurt2Physics.IDLE_CURRENT_MA, p.currents()[0], 1);
        assertEquals(1, p.bumpers());
        // Backing off opens it.
        p.command(-0.2, -0.2);
        run(p, t, 0.2);
        assertEquals(0, p.bumpers());
        assertTrue(p.x() < 2.27, "backed off to " + p.x());
    }

    @Test
    void aLightBoxIsPushedWithMoreCurrentAndNoBumper() {
        Kurt2Physics p = new Kurt2Physics(World.parse("room -2.5 -2.5 2.5 2.5\nbox b light 1.0 0 0.2 0.2 0 1.5", "room"),
                Kurt2Geometry.INDOOR);
        p.command(0.3, 0.3);
        long t = run(p, 0, 3.0);
        // 3 s at 0.3 m/s after a 0.15 s ramp: 0.9 - 0.0225 m travelled; contact after 0.68 m.
        double travelled = 0.9 - 0.0225;
        assertEquals(travelled, p.x(), 2e-3);
        World.Box b = p.world().box("b");
        assertEquals(1.0 + travelled - 0.68, b.x(), 2e-3, "the box moved with the front of the hull");
        assertEquals(0, b.y(), 1e-9);
        // 150 + 900 * 0.3 + 0.5 * 1.5 kg * 9.81 / 2 * 80 mA/N = 714.3 mA per side.
        assertEquals(714.3, p.currents()[0], 2);
        assertEquals(0, p.bumpers(), "the bumper needs more force than a light box takes");
        assertTrue(!p.stalling());
        p.command(0, 0);
        t = run(p, t, 0.5);
        assertEquals(Kurt2Physics.Outcome.PUSHED, p.outcome(0, t));
        Kurt2Physics.Event push = p.events().get(0);
        assertEquals(Kurt2Physics.EventKind.PUSH, push.kind());
        assertEquals("b", push.what());
        assertEquals(b.x() - 1.0, push.distance(), 1e-6);
        // Contact after 0.15 s ramp (0.0225 m) + 0.6575 m at 0.3 m/s = 2.34 s.
        assertEquals(2342, push.millis(), 20);
    }

    @Test
    void aHeavyBoxBlocksLikeAWall() {
        Kurt2Physics p = new Kurt2Physics(World.parse("room -2.5 -2.5 2.5 2.5\nbox b heavy 1.0 0 0.6 0.2", "room"),
                Kurt2Geometry.INDOOR);
        p.command(0.3, 0.3);
        long t = run(p, 0, 3.0);
        assertEquals(0.68, p.x(), 1e-3);
        assertEquals(1.0, p.world().box("b").x(), 0);
        assertEquals(1, p.bumpers());
        assertEquals(Kurt2Physics.Outcome.BLOCKED, p.outcome(0, t));
        assertEquals("box b", p.events().get(0).what());
    }

    @Test
    void aLightBoxPinnedAgainstAWallBlocks() {
        Kurt2Physics p = new Kurt2Physics(World.parse("room -2.5 -2.5 2.5 2.5\nbox b light 2.0 0 0.2 0.2\nstart 1.3 0 0", "room"),
                Kurt2Geometry.INDOOR);
        p.command(0.3, 0.3);
        long t = run(p, 0, 3.0);
        // The box goes from x = 2.0 until its far face meets the wall (x = 2.4), then the base stalls.
        assertEquals(2.4, p.world().box("b").x(), 1e-3);
        assertEquals(2.4 - 0.1 - 0.22, p.x(), 1e-3);
        assertEquals(1, p.bumpers());
        assertEquals(Kurt2Physics.Outcome.BLOCKED, p.outcome(0, t));
    }

    @Test
    void theExperimenterPutsADisplacedBoxBackWhenTheRobotIsAway() {
        Kurt2Physics p = new Kurt2Physics(World.parse("room -2.5 -2.5 2.5 2.5\nbox b light 0.5 0 0.2 0.2\nexperimenter 0.05",
                "room"), Kurt2Geometry.INDOOR);
        p.command(0.3, 0.3);
        long t = run(p, 0, 1.5);
        double pushedTo = p.world().box("b").x();
        assertTrue(pushedTo > 0.6, "pushed to " + pushedTo);
        // Back up 1.5 m and more: then the box is taken back to its mark.
        p.command(-0.5, -0.5);
        t = run(p, t, 4.0);
        assertEquals(0.5, p.world().box("b").x(), 1e-12);
        assertTrue(p.events().stream().anyMatch(e -> e.kind() == Kurt2Physics.EventKind.RESET && e.what().equals("b")),
                p.events().toString());
    }
}
