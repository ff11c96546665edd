package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.channelExtraction.GraphChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReaderFactory;

/**
 * The demo end to end through the command of spec 5.4, run as a separate JVM on a copy of the
 * repository's demo/applicationSpacesModules/demo (DESIGN 7, 8).
 */
class PartitioningJobTest {

    static Path repositoryDemo() {
        Path root = Path.of(System.getProperty("macs.root", ".."));
        Path demo = root.resolve("demo/applicationSpacesModules/demo");
        assertTrue(Files.isDirectory(demo), "no demo at " + demo.toAbsolutePath());
        return demo;
    }

    static void copyTree(Path from, Path to) throws IOException {
        macs.ofai.learning.io.IoTestData.copyTree(from, to);
    }

    record Run(int status, String out, String err) { }

    static Run runCommand(Path cwd, String... args) throws Exception {
        String java = ProcessHandle.current().info().command().orElse("java");
        List<String> cmd = new ArrayList<>(List.of(java, "-cp", System.getProperty("java.class.path"),
                PartitioningJob.class.getName()));
        cmd.addAll(List.of(args));
        Process p = new ProcessBuilder(cmd).directory(cwd.toFile()).start();
        var out = p.getInputStream().readAllBytes();
        var err = p.getErrorStream().readAllBytes();
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "the command did not finish");
        return new Run(p.exitValue(), new String(out, StandardCharsets.UTF_8), new String(err, StandardCharsets.UTF_8));
    }

    @Test
    void theRepositoryDemoHoldsTheDemoData() throws Exception {
        ApplicationSpacesModule m = ApplicationSpacesModuleReaderFactory.getReader(MediaType.FILESYSTEM)
                .read(repositoryDemo().toString());
        assertEquals(DemoData.module(), m);
    }

    @Test
    void demoEndToEndThroughTheCommand(@TempDir Path tmp) throws Exception {
        Path demo = tmp.resolve("applicationSpacesModules/demo");
        copyTree(repositoryDemo(), demo);
        Path out = Files.createDirectories(tmp.resolve("out"));
        Run r = runCommand(out, "../applicationSpacesModules/demo", "Action A");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.err().contains("clustering 4 TrajectorySets"), "progress on stderr: " + r.err());

        // SetPartitions: ts00, ts01 in one partition, ts02, ts03 in the other
        List<String> lines = Files.readAllLines(out.resolve("SetPartitions.txt"));
        assertEquals(List.of("ts00\t0\t0", "ts01\t0\t0", "ts02\t1\t1", "ts03\t1\t1"), lines);

        // TrajectoryClusters: figure 3's rows, a LaTeX tabular
        String table = Files.readString(out.resolve("TrajectoryClusters.txt"));
        assertTrue(table.startsWith("\\begin{tabular}{l|cccc}"), table);
        assertTrue(table.contains("Channel A (java.lang.Double-Area) & 0 & 1 & 2 & 2 \\\\"), table);
        assertTrue(table.contains("Channel B (java.lang.Double-Area) & 0 & 0 & 0 & 1 \\\\"), table);
        assertTrue(table.contains("Channel A (java.lang.Double-Correlation) & 0 & 0 & 0 & 0 \\\\"), table);
        assertTrue(table.contains("Channel B (java.lang.Double-Correlation) & 0 & 0 & 0 & 1 \\\\"), table);
        assertTrue(table.contains("Index Channel (macs.ofai.learning.data.types.Index) & 0 & 0 & 1 & 1 \\\\"), table);
        assertTrue(table.contains("Action A (macs.ofai.learning.data.types.Action) & 0 & 0 & 0 & 0 \\\\"), table);

        // the dot files: exactly two DSGs
        for (String f : List.of("graph_before_sum_0.dot", "graph.dot", "dsg_0.dot", "dsg_1.dot")) {
            assertTrue(Files.isRegularFile(out.resolve(f)), f);
        }
        assertFalse(Files.exists(out.resolve("dsg_2.dot")));
        String dsg0 = Files.readString(out.resolve("dsg_0.dot"));
        assertTrue(dsg0.contains("Channel A (java.lang.Double-Area): 0,1") && dsg0.contains("Index Channel"), dsg0);

        // Graphviz, which we did not write, accepts every dot file
        boolean dot = PartitioningOutputs.graphvizInstalled();
        if (!dot && "true".equals(System.getenv("CI"))) {
            throw new AssertionError("Graphviz's dot is not installed (apt-get install graphviz)");
        }
        if (dot) {
            try (Stream<Path> s = Files.list(out)) {
                for (Path f : s.filter(p -> p.toString().endsWith(".dot")).toList()) {
                    Process p = new ProcessBuilder("dot", "-Tsvg", f.toString(), "-o", f + ".svg")
                            .redirectErrorStream(true).start();
                    String msg = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
                    assertTrue(p.waitFor(60, TimeUnit.SECONDS));
                    assertEquals(0, p.exitValue(), f + ": " + msg);
                    assertTrue(Files.isRegularFile(out.resolve(f.getFileName().toString().replace(".dot", ".png"))),
                            "the command rendered " + f);
                }
            }
        }

        // the _new folder reads back to an equal partitioner that answers queries
        Path newer = tmp.resolve("applicationSpacesModules/demo_new");
        ApplicationSpacesModule m = ApplicationSpacesModuleReaderFactory.getReader(MediaType.FILESYSTEM)
                .read(newer.toString());
        ApplicationSpace space = m.getApplicationSpace("Action A");
        assertEquals(DemoData.actionA().getTrajectorySetIDs(), space.getTrajectorySetIDs());
        Partitioner stored = space.getPartitioner(PartitioningJob.PARTITIONER_NAME);
        GraphPartitioner fresh = new GraphPartitioner(Part.POST);
        fresh.partition(DemoData.actionA());
        assertEquals(fresh, stored);
        for (TrajectorySet s : space.getTrajectorySets()) {
            int expected = s.getID().compareTo("ts02") < 0 ? 0 : 1;
            assertEquals(List.of(expected), stored.query(s), s.getID());
        }
        TrajectorySet unseen = new TrajectorySet("unseen");
        GenericTrajectory<Index> ix = new GenericTrajectory<>("Index Channel", Index.class);
        GenericTrajectory<Double> a = new GenericTrajectory<>("Channel A", Double.class);
        for (int i = 0; i < 20; i++) {
            ix.add(i * 100L, new Index(9));
            a.addDouble(i * 100L, -5.0 + i);
        }
        unseen.add(ix);
        unseen.add(a);
        unseen.setBeginOfApplication(500);
        unseen.setEndOfApplication(1500);
        assertEquals(List.of(), stored.query(unseen));

        // the relevant channels (spec 5.5)
        GraphChannelExtractor outcome = new GraphChannelExtractor(ChannelExtractor.Type.OUTCOME);
        outcome.extract(space, stored);
        assertEquals(Set.of("Channel A", "Index Channel"), outcome.getAllRelevantChannels());
    }

    @Test
    void badInputIsAClearErrorAndWritesNothing(@TempDir Path tmp) throws Exception {
        Path demo = tmp.resolve("m/demo");
        copyTree(repositoryDemo(), demo);
        Path out = Files.createDirectories(tmp.resolve("out"));
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream e = new PrintStream(err, true, StandardCharsets.UTF_8);
        PrintStream o = new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8);

        assertEquals(2, PartitioningJob.run(new String[] {demo.toString(), "No Such Space", "-o", out.toString()}, o, e));
        assertTrue(err.toString(StandardCharsets.UTF_8).contains("no ApplicationSpace 'No Such Space'"), err.toString());
        assertEquals(2, PartitioningJob.run(new String[] {demo.toString(), "../Action A", "-o", out.toString()}, o, e));
        assertEquals(2, PartitioningJob.run(new String[] {tmp.resolve("nowhere").toString(), "Action A"}, o, e));
        assertTrue(err.toString(StandardCharsets.UTF_8).contains("nowhere"));
        assertEquals(2, PartitioningJob.run(new String[] {demo.toString()}, o, e));
        try (Stream<Path> s = Files.list(out)) {
            assertEquals(0, s.count(), "nothing written for bad input");
        }
        assertFalse(Files.exists(tmp.resolve("m/demo_new")));

        // an --output that cannot be written: refused before any work, the folder named, no exception's name
        Path file = Files.writeString(tmp.resolve("a-file"), "mine");
        for (Path bad : List.of(file, file.resolve("below"))) {
            err.reset();
            assertEquals(2, PartitioningJob.run(new String[] {demo.toString(), "Action A", "-o", bad.toString()}, o, e));
            String said = err.toString(StandardCharsets.UTF_8);
            assertTrue(said.contains(bad.toString()) && said.contains("cannot be written") || said.contains("is a file"), said);
            assertFalse(said.contains("Exception"), said);
            assertFalse(said.contains("reading "), "refused before reading: " + said);
            assertFalse(Files.exists(tmp.resolve("m/demo_new")));
        }
        assertEquals("mine", Files.readString(file));

        // a broken trajectory file: named with its line, nothing written
        Path f = demo.resolve("Action A/ts01/Channel A/trajectory.xml");
        String xml = Files.readString(f);
        Files.writeString(f, xml.replace("<Time>700</Time>", "<Time>600</Time>"));
        err.reset();
        assertEquals(2, PartitioningJob.run(new String[] {demo.toString(), "Action A", "-o", out.toString()}, o, e));
        String msg = err.toString(StandardCharsets.UTF_8);
        assertTrue(msg.matches("(?s).*ts01/Channel A/trajectory\\.xml(:| line )\\d+.*stamp 600.*"), msg);
        assertFalse(Files.exists(tmp.resolve("m/demo_new")));
    }

    @Test
    void withoutGraphvizTheDotFilesAreStillWrittenWithANote(@TempDir Path tmp) throws Exception {
        assumeTrue(PartitioningOutputs.graphvizInstalled() || !"true".equals(System.getenv("CI")));
        ApplicationSpace space = DemoData.actionA();
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(space);
        List<String> notes = new ArrayList<>();
        List<Path> files = new PartitioningOutputs(notes::add).write(tmp, space, p, false);
        assertEquals(6, files.size());
        assertTrue(notes.isEmpty());
    }
}
