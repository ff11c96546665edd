package macs.ofai.robot.kurt2;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import macs.ofai.robot.kurt2.world.World;
import org.junit.jupiter.api.Test;

/**
 * The driver's timing rules in simulated time, where they hold to the step: the command every
 * 10 ms, the zero speed 0.6 s after the last command, every sensor frame once a cycle, the silence
 * of the base; and that stepped parts refuse what only threaded ones do.
 */
class Kurt2LockstepTest {

    @Test
    void theCommandIsSentEveryPeriodAndDropsToZeroAfter600ms() throws Exception {
        try (Kurt2Lockstep loop = Kurt2Lockstep.inProcess(World.emptyRoom(2.5), Kurt2Geometry.INDOOR, 5_000)) {
            loop.driver().setWheelSpeeds(0.3, 0.3);
            long t0 = loop.clock().millis();
            loop.run(1000);
            List<Kurt2Simulator.Received> rx = loop.simulator().received();
            long moving = rx.stream().filter(r -> r.command().equals(Kurt2Command.SpeedCm.of(30, 30))).count();
            long firstZero = rx.stream().filter(r -> r.command().equals(Kurt2Command.SpeedCm.of(0, 0))).findFirst()
                    .orElseThrow().timeMillis();
            // One command a period from the first one (at 10 ms) until more than 600 ms have passed.
            assertEquals(60, moving, "30 cm/s commands");
            assertEquals(t0 + 610, firstZero, "the first zero speed");
            assertEquals(100, rx.size(), "a command every 10 ms");
            assertEquals(1, loop.driver().commandTimeouts());
            assertEquals(0.0, loop.simulator().wheelSpeeds()[0], 0, "stopped after the deceleration");
            assertEquals(0, loop.lostFrames());
        }
    }

    @Test
    void everySensorFrameComesOnceACycle() throws Exception {
        try (Kurt2Lockstep loop = Kurt2Lockstep.inProcess(World.emptyRoom(2.5), Kurt2Geometry.INDOOR, 5_000)) {
            loop.run(1000);
            // 11 frames a cycle, INFO_1 once a second (at cycle 1): 100 cycles.
            assertEquals(100 * Kurt2Simulator.FRAMES_PER_CYCLE + 1, loop.driver().framesReceived());
            assertEquals(100 * Kurt2Simulator.FRAMES_PER_CYCLE + 1, loop.simulator().framesSent());
            assertEquals(0, loop.driver().malformedFrames());
        }
    }

    @Test
    void aSilentBaseIsAFaultAfterFiveSeconds() throws Exception {
        InProcessCanNetwork net = new InProcessCanNetwork("quiet0");
        SimulatedClock clock = new SimulatedClock(0);
        CanBus tap = net.open();
        try (Kurt2 base = Kurt2.stepped(net.open(), Kurt2Geometry.INDOOR, clock)) {
            for (int i = 0; i < 500; i++) {
                clock.advance(10);
                base.sendPeriod();
            }
            assertEquals(null, base.lastFault(), "5.0 s of silence");
            clock.advance(10);
            base.sendPeriod();
            Kurt2.Fault f = base.lastFault();
            assertTrue(f != null && f.reason().startsWith("no frame from the base for 5000 ms"), "5.01 s of silence: " + f);
            assertEquals(5010, f.timeMillis());
            CanFrame last = null;
            for (CanFrame x; (x = tap.receive(0)) != null; ) {
                last = x;
            }
            assertEquals("001#00000103FF0103FF", String.valueOf(last), "the hard stop went out");
        } finally {
            tap.close();
        }
        try (Kurt2 threaded = new Kurt2(net.open(), Kurt2Geometry.INDOOR)) {
            assertThrows(IllegalStateException.class, threaded::sendPeriod);
            assertThrows(IllegalStateException.class, () -> threaded.receiveFrames(1, 0));
        }
    }
}
