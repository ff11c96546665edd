package macs.ofai.robot.kurt2.behaviour;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

import macs.ofai.robot.kurt2.AdcChannel;
import macs.ofai.robot.kurt2.Kurt2;
import macs.ofai.robot.kurt2.Kurt2Geometry;
import macs.ofai.robot.kurt2.Kurt2Lockstep;
import macs.ofai.robot.kurt2.world.Kurt2Physics;
import macs.ofai.robot.kurt2.world.World;
import org.junit.jupiter.api.Test;

/**
 * The exploration in the traversability world (kurt2-jni/worlds/traversability.world), in
 * simulated time: the base explores on its own, every outcome of drive-forward occurs, and what
 * its front sensors showed before each drive-forward from a plain view goes with what the drive
 * did (a clear or far view: free; something close that both front corners see: blocked; something
 * close neither sees: a carton pushed), which is what makes traversability learnable from the
 * recordings. Drive-forward is tried from views that are not plain too (a share of them, issue
 * 23), whatever they lead to; and in the gaps world (a 0.7 m gap between a crate and a wall, a
 * dead end) the base does not wedge: no 20 cm cell holds more than 5 % of the drives, and it
 * escapes small places by looking around.
 */
class ExplorationPolicyTest {
    static final Path WORLD = Path.of(System.getProperty("macs.root", "..")).resolve("kurt2-jni/worlds/traversability.world");

    /** What the front sensors show, in the policy's terms: "clear", "far", "close wide", "close narrow", else "other". */
    private static String view(Kurt2 base) {
        int us = base.adc(AdcChannel.ULTRASOUND_FRONT);
        boolean left = base.adc(AdcChannel.IR_LEFT_FRONT) >= 100;
        boolean right = base.adc(AdcChannel.IR_RIGHT_FRONT) >= 100;
        if (us > 1000) {
            return left || right ? "other" : "clear";
        }
        double cm = macs.ofai.robot.kurt2.Kurt2Protocol.ultrasoundCm(Math.max(100, us));
        if (cm >= ExplorationPolicy.Settings.DEFAULT.clearCm()) {
            return left || right ? "other" : "far";
        }
        if (cm <= ExplorationPolicy.Settings.DEFAULT.closeCm()) {
            return left && right ? "close wide" : !left && !right ? "close narrow" : "other";
        }
        return "other";
    }

    /** The base exploring a world in simulated time: its drive-forward applications, and a hook at the begin of each. */
    record Exploration(Kurt2Lockstep loop, Kurt2 base, BehaviourRunner runner, ExplorationPolicy policy,
            List<BehaviourRunner.Application> drives, List<java.util.function.LongConsumer> hooks) implements AutoCloseable {

        static Exploration of(Path world, long seed) throws Exception {
            Kurt2Lockstep loop = Kurt2Lockstep.inProcess(World.read(world), Kurt2Geometry.INDOOR, 1_700_000_000_000L);
            Kurt2 base = loop.driver();
            base.setRecording(false);
            BehaviourRunner runner = new BehaviourRunner(base);
            ExplorationPolicy policy = new ExplorationPolicy(runner, ExplorationPolicy.Settings.DEFAULT, seed);
            Exploration e = new Exploration(loop, base, runner, policy, new ArrayList<>(), new ArrayList<>());
            runner.addListener(a -> {
                if (a.behaviour() instanceof Behaviour.DriveForward) {
                    e.drives().add(a);
                }
            });
            loop.every(BehaviourRunner.CONTROL_PERIOD_MS, t -> {
                boolean idle = runner.idle();
                runner.update();
                policy.update();
                if (idle && Behaviour.DriveForward.NAME.equals(runner.activeBehaviour())) {
                    e.hooks().forEach(h -> h.accept(t));
                }
            });
            return e;
        }

        /** Calls {@code hook} with the time of each drive-forward's begin. */
        void atDriveBegin(java.util.function.LongConsumer hook) {
            hooks.add(hook);
        }

        @Override
        public void close() throws Exception {
            loop.close();
        }
    }

    @Test
    void theViewBeforeADriveTellsItsOutcome() throws Exception {
        int wanted = 200;
        try (Exploration x = Exploration.of(WORLD, 2)) {
            Kurt2Lockstep loop = x.loop();
            BehaviourRunner runner = x.runner();
            ExplorationPolicy policy = x.policy();
            List<BehaviourRunner.Application> drives = x.drives();
            Map<Long, String> views = new HashMap<>();
            x.atDriveBegin(t -> views.put(t, view(x.base())));
            assertTrue(loop.runPaced(0, () -> drives.size() >= wanted, 3 * 3600_000L),
                    "only " + drives.size() + " drive-forward applications in 3 hours of simulated time");
            Map<String, Integer> table = new TreeMap<>();
            for (BehaviourRunner.Application a : drives) {
                Kurt2Physics.Outcome o = loop.simulator().outcome(a.beginMillis(), a.endMillis());
                table.merge(views.get(a.beginMillis()) + " -> " + o, 1, Integer::sum);
            }
            System.out.println("view before drive-forward -> outcome, " + wanted + " drives: " + table + "; escapes "
                    + policy.escapes() + "; " + runner.applications() + " applications in " + loop.steps() / 100 + " s");
            int otherViews = 0;
            for (Map.Entry<String, Integer> e : table.entrySet()) {
                String k = e.getKey();
                String view = k.substring(0, k.indexOf(" -> "));
                String outcome = k.substring(k.indexOf(" -> ") + 4);
                String expected = switch (view) {
                    case "clear", "far" -> "FREE";
                    case "close wide" -> "BLOCKED";
                    case "close narrow" -> "PUSHED";
                    default -> null; // tried from a view that is not plain: anything may happen
                };
                if (expected == null) {
                    otherViews += e.getValue();
                } else {
                    assertEquals(expected, outcome, "drives from a '" + view + "' view: " + table);
                }
            }
            assertTrue(policy.anyViewDrives() > 0 && otherViews > 0,
                    "drive-forward is tried from views that are not plain: " + policy.anyViewDrives() + ", " + table);
            for (Kurt2Physics.Outcome o : Kurt2Physics.Outcome.values()) {
                assertTrue(table.keySet().stream().anyMatch(k -> k.endsWith(" " + o)), "no drive ended " + o + ": " + table);
            }
            assertEquals(0, loop.lostFrames());
        }
    }

    @Test
    void inTheGapsWorldTheBaseCoversTheRoomAndEscapesSmallPlaces() throws Exception {
        Path gaps = WORLD.resolveSibling("gaps.world");
        int wanted = 300;
        try (Exploration e = Exploration.of(gaps, 1)) {
            Kurt2Lockstep loop = e.loop();
            ExplorationPolicy policy = e.policy();
            List<BehaviourRunner.Application> drives = e.drives();
            Coverage coverage = new Coverage();
            e.atDriveBegin(t -> {
                var pose = loop.simulator().pose(); // where the drive begins, as the application log has it
                coverage.add(pose.x(), pose.y());
            });
            assertTrue(loop.runPaced(0, () -> drives.size() >= wanted, 4 * 3600_000L),
                    "only " + drives.size() + " drive-forward applications in 4 hours of simulated time");
            System.out.println("gaps world, " + wanted + " drives: " + coverage.summary() + "; escapes " + policy.escapes()
                    + ", of them from small places " + policy.stuckEscapes());
            assertTrue(coverage.largestShare() <= 0.05, coverage.summary());
            assertTrue(policy.escapes() > 0, "escape is seen: " + policy.escapes());
        }
    }
}
