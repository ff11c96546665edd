package macs.ofai.robot.esgm;

import java.util.Locale;

import macs.ofai.robot.kurt2.Odometry;
import macs.ofai.robot.kurt2.behaviour.BehaviourRunner;
import macs.ofai.robot.kurt2.behaviour.Coverage;

/**
 * The robot's application log: one tab-separated line per behaviour application, as
 * {@code Kurt2Robot --log-applications} and {@code Kurt2Record} write it and {@code bin/affordances
 * evaluate --applications} reads it:
 *
 * <pre>
 * behaviour  begin-ms  end-ms  result  [truth  x  y  theta  cell]
 * </pre>
 *
 * The first four columns always (the behaviour's name, the begin and end of the application on the
 * driver's clock, how the runner ended it: COMPLETED, SAFETY_STOP, …); in a simulated world also the
 * simulator's ground truth over the application (FREE, BLOCKED, PUSHED: the learning never sees
 * it), the true pose at its begin (m, m, rad) and that pose's {@value Coverage#CELL_M} m cell
 * ({@code column,row}).
 */
public final class ApplicationLog {
    private ApplicationLog() {
    }

    /** The line of {@code a}; {@code applied} is the simulator's record of it, or null (a real base). */
    public static String line(BehaviourRunner.Application a, SimulatedRobot.Applied applied) {
        String head = a.behaviour().name() + "\t" + a.beginMillis() + "\t" + a.endMillis() + "\t" + a.result();
        if (applied == null || applied.truePose() == null) {
            return head;
        }
        Odometry.Pose p = applied.truePose();
        return head + String.format(Locale.ROOT, "\t%s\t%.3f\t%.3f\t%.4f\t%s", applied.truth(), p.x(), p.y(), p.theta(),
                Coverage.cell(p.x(), p.y()));
    }
}
