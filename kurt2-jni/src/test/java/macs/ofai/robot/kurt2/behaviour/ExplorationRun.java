package macs.ofai.robot.kurt2.behaviour;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

import macs.ofai.robot.kurt2.AdcChannel;
import macs.ofai.robot.kurt2.Kurt2;
import macs.ofai.robot.kurt2.Kurt2Geometry;
import macs.ofai.robot.kurt2.Kurt2Lockstep;
import macs.ofai.robot.kurt2.world.Kurt2Physics;
import macs.ofai.robot.kurt2.world.World;

/** Scratch: the policy in a world; the cue at each drive-forward against the ground truth. */
public final class ExplorationRun {
    public static void main(String[] args) throws Exception {
        World w = World.read(Path.of(args[0]));
        int n = Integer.parseInt(args[1]);
        long seed = args.length > 2 ? Long.parseLong(args[2]) : 1;
        try (Kurt2Lockstep loop = Kurt2Lockstep.inProcess(w, Kurt2Geometry.INDOOR, 1_700_000_000_000L)) {
            Kurt2 base = loop.driver();
            base.setRecording(false);
            BehaviourRunner runner = new BehaviourRunner(base);
            ExplorationPolicy policy = new ExplorationPolicy(runner, ExplorationPolicy.Settings.DEFAULT, seed);
            Map<Long, String> cues = new java.util.HashMap<>();
            List<BehaviourRunner.Application> apps = new ArrayList<>();
            runner.addListener(a -> {
                if (a.behaviour() instanceof Behaviour.DriveForward) {
                    apps.add(a);
                }
            });
            final String[] cue = new String[1];
            loop.every(20, t -> {
                boolean idle = runner.idle();
                runner.update();
                policy.update();
                if (idle && !runner.idle() && "drive-forward".equals(runner.activeBehaviour())) {
                    int us = base.adc(AdcChannel.ULTRASOUND_FRONT);
                    cue[0] = (us > 1000 ? "clear" : us <= 254 ? "close" : us >= 570 ? "far" : "MID") + "/" + (base.adc(AdcChannel.IR_LEFT_FRONT) >= 100 ? "L" : "-")
                            + (base.adc(AdcChannel.IR_RIGHT_FRONT) >= 100 ? "R" : "-") + " us=" + us;
                    macs.ofai.robot.kurt2.Odometry.Pose tp = loop.simulator().pose();
                    StringBuilder rel = new StringBuilder();
                    for (World.Box b : loop.simulator().world().boxes()) {
                        double dx = b.x() - tp.x(), dy = b.y() - tp.y();
                        double fx = dx * Math.cos(tp.theta()) + dy * Math.sin(tp.theta());
                        double fy = -dx * Math.sin(tp.theta()) + dy * Math.cos(tp.theta());
                        if (fx > -0.3 && fx < 1.0 && Math.abs(fy) < 0.5) {
                            rel.append(String.format(" %s@(%.2f,%.2f)", b.name(), fx, fy));
                        }
                    }
                    rel.append(String.format(" pose(%.3f,%.3f,%.1f)", tp.x(), tp.y(), Math.toDegrees(Math.IEEEremainder(tp.theta(), 2 * Math.PI))));
                    for (AdcChannel ch : List.of(AdcChannel.IR_LEFT_FRONT, AdcChannel.IR_RIGHT_FRONT, AdcChannel.ULTRASOUND_FRONT)) {
                        rel.append(" ").append(ch).append("=").append(base.adc(ch));
                    }
                    cues.put(base.clock().millis(), cue[0] + rel);
                }
            });
            long t0 = System.nanoTime();
            loop.runPaced(0, () -> apps.size() >= n, Long.parseLong(args.length > 3 ? args[3] : "3600") * 1000);
            double wall = (System.nanoTime() - t0) / 1e9;
            Map<String, Integer> table = new TreeMap<>();
            for (int i = 0; i < apps.size(); i++) {
                BehaviourRunner.Application a = apps.get(i);
                Kurt2Physics.Outcome o = loop.simulator().outcome(a.beginMillis(), a.endMillis());
                String c = cues.getOrDefault(a.beginMillis(), "none ?");
                String k = c.substring(0, c.indexOf(' ')) + " -> " + o + " (" + a.result() + ")";
                table.merge(k, 1, Integer::sum);
                if (c.startsWith("close/--") && o == Kurt2Physics.Outcome.BLOCKED
                        || (c.startsWith("far") || c.startsWith("clear")) && o != Kurt2Physics.Outcome.FREE
                        || c.startsWith("close/LR") && o != Kurt2Physics.Outcome.BLOCKED) {
                    System.out.println("  " + c + " " + loop.simulator().events().stream()
                            .filter(e -> e.millis() >= a.beginMillis() && e.millis() <= a.endMillis()).toList());
                }
            }
            table.forEach((k, v) -> System.out.println(v + "\t" + k));
            System.out.printf("%d drive-forward, %d steps = %.0f s simulated in %.1f s wall (%.0fx), lost %d, looks %d, runner apps %d%n",
                    apps.size(), loop.steps(), loop.steps() / 100.0, wall, loop.steps() / 100.0 / wall, loop.lostFrames(),
                    policy.looks(), runner.applications());
            System.out.println(policy.views() + " escapes " + policy.escapes());
            System.out.println(loop.simulator().events().stream().filter(e -> e.kind() == Kurt2Physics.EventKind.RESET).count() + " resets");
        }
    }
}
