package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter;

/**
 * The spec 5.4 command in a JVM of small heap (issue 10: with -Xmx256m a 100 MB attribute, a 200 MB
 * {@code <Id>} or a 300 MB comment ended in an OutOfMemoryError stack trace naming no file): hostile
 * files end in one line naming file and line; input that really needs more memory ends in one line
 * naming the input and the heap's limit; never a stack trace.
 */
class PartitioningJobLimitsTest {
    private static final long HUGE = 100L << 20;

    record Ran(int status, String err) {
    }

    /** Runs the command as bin/PartitioningModule does: with the throughput collector. */
    private static Ran partitioningModule(Path dir, String heap, String... args) throws Exception {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                heap, "-XX:+UseParallelGC", "-cp", System.getProperty("java.class.path"), PartitioningJob.class.getName()));
        cmd.addAll(List.of(args));
        Path err = dir.resolve("err.txt");
        Process p = new ProcessBuilder(cmd).directory(dir.toFile()).redirectErrorStream(false)
                .redirectError(err.toFile()).redirectOutput(dir.resolve("out.txt").toFile()).start();
        assertTrue(p.waitFor(300, TimeUnit.SECONDS), "PartitioningModule did not end");
        return new Ran(p.exitValue(), Files.readString(err));
    }

    private static Path demo(Path dir) throws IOException {
        Path loc = dir.resolve("demo");
        new ApplicationSpacesModuleFileWriter().write(DemoData.module(), loc);
        return loc;
    }

    /** Rewrites {@code file} with {@code HUGE} characters 'x' at the '@' of {@code template}. */
    private static void huge(Path file, String template) throws IOException {
        int at = template.indexOf('@');
        try (OutputStream out = Files.newOutputStream(file)) {
            out.write(template.substring(0, at).getBytes(StandardCharsets.UTF_8));
            byte[] block = "x".repeat(1 << 16).getBytes(StandardCharsets.UTF_8);
            for (long n = 0; n < HUGE; n += block.length) {
                out.write(block);
            }
            out.write(template.substring(at + 1).getBytes(StandardCharsets.UTF_8));
        }
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "attribute|<GenericTrajectory|<GenericTrajectory a=\"@\"|3|attribute value",
        "Id|<Id>Channel A</Id>|<Id>@</Id>|4|longer than",
        "comment|<GenericTrajectory>|<!--@--><GenericTrajectory>|3|comment",
    })
    void aHugeTokenIsAnErrorNamingFileAndLine(String what, String from, String to, int line, String words,
            @TempDir Path dir) throws Exception {
        Path loc = demo(dir);
        Path file = loc.resolve("Action A/ts01/Channel A/trajectory.xml");
        String xml = Files.readString(file);
        assertTrue(xml.contains(from), xml);
        huge(file, xml.replaceFirst(java.util.regex.Pattern.quote(from), to));
        Ran r = partitioningModule(dir, "-Xmx64m", loc.toString(), "Action A");
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains(file + ":" + line + ": ") && r.err().contains(words), r.err());
        assertFalse(r.err().contains("OutOfMemoryError") || r.err().contains("\tat "), "no stack trace: " + r.err());
    }

    @Test
    void runningOutOfMemoryIsReportedNamingTheInputAndTheHeap(@TempDir Path dir) throws Exception {
        ApplicationSpacesModule m = new ApplicationSpacesModule("big");
        ApplicationSpace space = new ApplicationSpace("big space");
        int n = 400_000;
        long[] times = new long[n];
        double[] values = new double[n];
        for (int i = 0; i < n; i++) {
            times[i] = 10L * i;
            values[i] = Math.sin(i / 100.0);
        }
        for (int s = 0; s < 3; s++) {
            TrajectorySet set = new TrajectorySet("ts" + s);
            set.add(GenericTrajectory.ofDoubles("channel", times, values));
            space.addTrajectorySet(set);
        }
        m.addApplicationSpace(space);
        Path loc = dir.resolve("big");
        new ApplicationSpacesModuleFileWriter().write(m, loc);
        Ran r = partitioningModule(dir, "-Xmx16m", loc.toString(), "big space");
        assertEquals(1, r.status(), r.err());
        assertTrue(r.err().contains("out of memory while") && r.err().contains(loc.toString())
                && r.err().contains("limited to") && r.err().contains("-Xmx"), r.err());
        assertFalse(r.err().contains("\tat ") || r.err().contains("Exception in thread"), "no stack trace: " + r.err());
    }
}
