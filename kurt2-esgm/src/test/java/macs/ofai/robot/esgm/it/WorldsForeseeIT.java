package macs.ofai.robot.esgm.it;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;

import macs.ofai.robot.esgm.HeldOutEvaluation;
import macs.ofai.robot.esgm.Kurt2Record;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The affordances foresee in every world of {@code kurt2-jni/worlds} (issue 23): a training
 * recording of 300 drive-forward applications (seed 1, the world's start) and a held-out one of 150
 * (seed 2, another start pose), made as the kurt2-sim deployment records ({@link Kurt2Record});
 * {@code bin/affordances evaluate} learns from the first with the deployment's learning modules and
 * foresees the second, beside the majority answer and 1-NN on the truth. Held to
 * {@link HeldOutEvaluation#assertForesees} with a least recall of {@value #RECALL} for every class
 * of five or more training applications (in the clutter world a carton pushed into a crate is
 * blocked and looks like a push; 1-NN on the truth does no better there: the figures are in the
 * README). The exploration covers each world: no 20 cm cell holds more than 5 % of the training
 * drives, and in the gaps world (0.7 m between crate and wall, a dead end) escapes are in the log.
 */
class WorldsForeseeIT {
    static final Path ROOT = Path.of(System.getProperty("macs.root", "..")).toAbsolutePath().normalize();
    static final double RECALL = 0.6;

    @ParameterizedTest(name = "{0}")
    @CsvSource({"traversability, 2.0, 6.0, -45", "corridor, 8.5, 2.0, 90", "clutter, 5.8, 3.0, 180", "gaps, 1.0, 5.0, -30"})
    @Timeout(1200)
    void theAffordancesForeseeAHeldOutRecording(String world, double x, double y, double heading, @TempDir Path dir)
            throws Exception {
        Path file = ROOT.resolve("kurt2-jni/worlds/" + world + ".world");
        Kurt2Record.Summary training = Kurt2Record.record(new Kurt2Record.Settings(file, dir.resolve("training"), 1, 300,
                null));
        Kurt2Record.Summary heldOut = Kurt2Record.record(new Kurt2Record.Settings(file, dir.resolve("held-out"), 2, 150,
                new double[] {x, y, Math.toRadians(heading)}));
        System.out.println(world + ": " + training.text() + "\n" + world + ": " + heldOut.text());

        // coverage and escapes, from the application log
        Map<String, Integer> cells = new TreeMap<>();
        int drives = 0;
        int escapes = 0;
        for (String line : Files.readAllLines(dir.resolve("training/applications.tsv"))) {
            String[] f = line.split("\t");
            if (f[0].equals("drive-forward")) {
                drives++;
                cells.merge(f[8], 1, Integer::sum);
            } else if (f[0].equals("escape")) {
                escapes++;
            }
        }
        int fullest = cells.values().stream().max(Integer::compare).orElse(0);
        System.out.printf(Locale.ROOT, "%s: %d drives in %d cells, the fullest %.1f %%; %d escapes%n", world, drives,
                cells.size(), 100.0 * fullest / drives, escapes);
        assertTrue(fullest <= 0.05 * drives, world + ": a cell holds " + fullest + " of " + drives + " drives");
        if (world.equals("gaps")) {
            assertTrue(escapes > 0, "no escape in the gaps world's log");
        }

        Map<String, Object> r = HeldOutEvaluation.run(List.of("--train", dir.resolve("training").toString(), "--test",
                dir.resolve("held-out").toString(), "--deployment",
                ROOT.resolve("config/deployments/kurt2-sim.xml").toString()));
        System.out.println(world + ": " + HeldOutEvaluation.summary(r));
        HeldOutEvaluation.assertForesees(r, RECALL);
    }
}
