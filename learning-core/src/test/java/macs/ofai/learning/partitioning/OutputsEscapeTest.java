package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.demo.DemoData;

/**
 * IDs full of the text formats' special characters keep SetPartitions.txt one line a set, the
 * LaTeX table valid and the dot files acceptable to Graphviz (issue 10: an ID with a newline split
 * a line of SetPartitions.txt; such IDs are now refused at the door, what remains must be escaped).
 */
class OutputsEscapeTest {
    private static final List<String> IDS = List.of("a&b_%1", "quote\" back\\slash", "{x}#~^$", "tab-like \\t");

    @Test
    void specialCharactersAreEscaped(@TempDir Path dir) throws Exception {
        ApplicationSpace demo = DemoData.module().getApplicationSpace(DemoData.SPACE);
        ApplicationSpace space = new ApplicationSpace("odd \"space\"");
        int i = 0;
        for (TrajectorySet s : demo.getTrajectorySets()) {
            TrajectorySet copy = new TrajectorySet(IDS.get(i++));
            for (GenericTrajectory<?> t : s.getTrajectories()) {
                copy.add(t.copy());
            }
            space.addTrajectorySet(copy);
        }
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(space);
        new PartitioningOutputs(m -> { }).write(dir, space, p, false);
        List<String> lines = Files.readAllLines(dir.resolve("SetPartitions.txt"), StandardCharsets.UTF_8);
        assertEquals(space.size(), lines.size(), String.join("\n", lines));
        for (String line : lines) {
            String[] f = line.split("\t", -1);
            assertEquals(3, f.length, line);
            assertTrue(space.getTrajectorySetIDs().contains(f[0]), line);
        }
        String latex = Files.readString(dir.resolve("TrajectoryClusters.txt"));
        assertTrue(latex.contains("a\\&b\\_\\%1") && latex.contains("\\{x\\}\\#\\textasciitilde{}\\textasciicircum{}\\$")
                && latex.contains("back\\textbackslash{}slash"), latex);
        boolean dot = PartitioningOutputs.graphvizInstalled();
        if (!dot && "true".equals(System.getenv("CI"))) {
            throw new AssertionError("Graphviz's dot is not installed (apt-get install graphviz)");
        }
        assumeTrue(dot, "Graphviz's dot is not installed (Debian package graphviz): dot files not checked");
        try (var s = Files.list(dir)) {
            for (Path f : s.filter(x -> x.toString().endsWith(".dot")).toList()) {
                Process pr = new ProcessBuilder("dot", "-Tsvg", f.toString(), "-o", "/dev/null").redirectErrorStream(true).start();
                String out = new String(pr.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
                assertTrue(pr.waitFor(60, TimeUnit.SECONDS));
                assertEquals(0, pr.exitValue(), f + ": " + out);
            }
        }
    }
}
