package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.demo.SyntheticSpaces;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter;

/**
 * The partitioning command killed with SIGKILL (separate JVMs) at 20 random moments of writing
 * {@code <location>_new} (from the staging of its sets, which runs beside the partitioning, to its
 * end), where none existed and where one did: after every kill a reader finds
 * the old {@code _new} (or none, where none was) or the new one, whole — never a mix, never half
 * — no killed run's staging accumulates, and a run to the end leaves no staging folder at all.
 */
class KilledNewModuleTest {
    private static final String SPACE = "lift";
    private static final int KILLS = 20;
    /**
     * The progress line after which the command writes {@code _new}: its sets are staged from then
     * on, while the space is partitioned, and the rest follows ("writing ...").
     */
    private static final String WRITING_BEGINS = "staging ";

    private final ApplicationSpacesModuleFileReader reader = new ApplicationSpacesModuleFileReader();

    @Test
    void killedWhileWritingANewNewLeavesNoneOrTheWholeNewOne(@TempDir Path tmp) throws Exception {
        Path loc = stored(tmp, 1);
        Path newer = loc.resolveSibling("lift_new");
        List<ApplicationSpace> expected = expected(loc);
        double seconds = calibrate(tmp, loc);
        clear(newer);
        Random random = new Random(11);
        int hits = 0;
        for (int k = 0; k < KILLS; k++) {
            clear(newer);
            hits += killWhileWriting(tmp, loc, random, seconds) ? 1 : 0;
            // none (as before), or the new one whole
            if (Files.exists(newer)) {
                assertEquals(expected, spaces(newer), "kill " + k + ": the new module, whole");
            }
            assertTrue(AtomicNewModuleTest.hidden(tmp).size() <= 2, "kill " + k + ": stagings accumulate: "
                    + AtomicNewModuleTest.hidden(tmp));
        }
        finishAndCheckClean(tmp, loc, newer, expected);
        System.out.println("KilledNewModuleTest (new _new): " + hits + " of " + KILLS
                + " kills hit a running writer (write phase " + seconds + " s)");
        assertTrue(hits >= KILLS / 4, "too few kills hit the writer: " + hits);
    }

    @Test
    void killedWhileReplacingAnExistingNewLeavesTheOldOrTheNewOneWhole(@TempDir Path tmp) throws Exception {
        Path loc = stored(tmp, 1);
        Path newer = loc.resolveSibling("lift_new");
        double seconds = calibrate(tmp, loc);
        // the existing _new: what the command wrote from version 1 of the module; the module then
        // changes (other data, more sets), so that old and new _new differ in every set
        Path pristine = tmp.resolve("pristine");
        Files.move(newer, pristine);
        List<ApplicationSpace> old = spaces(pristine);
        stored(tmp, 2);
        List<ApplicationSpace> expected = expected(loc);
        Random random = new Random(12);
        int hits = 0;
        for (int k = 0; k < KILLS; k++) {
            clear(newer);
            copyTree(pristine, newer);
            hits += killWhileWriting(tmp, loc, random, seconds) ? 1 : 0;
            List<ApplicationSpace> now = spaces(newer);
            assertTrue(now.equals(old) || now.equals(expected), "kill " + k + ": neither the old nor the new _new, "
                    + "whole: " + now);
            assertTrue(AtomicNewModuleTest.hidden(tmp).size() <= 2, "kill " + k + ": stagings accumulate: "
                    + AtomicNewModuleTest.hidden(tmp));
        }
        finishAndCheckClean(tmp, loc, newer, expected);
        System.out.println("KilledNewModuleTest (existing _new): " + hits + " of " + KILLS
                + " kills hit a running writer (write phase " + seconds + " s)");
        assertTrue(hits >= KILLS / 4, "too few kills hit the writer: " + hits);
    }

    /** Writes version {@code v} of the module at {@code tmp/lift}, returns its folder. */
    private static Path stored(Path tmp, int v) throws IOException {
        ApplicationSpacesModule m = new ApplicationSpacesModule("lift");
        m.addApplicationSpace(SyntheticSpaces.lift(60 + 10 * v, 8, 64, 0.01, v));
        Path loc = tmp.resolve("lift");
        new ApplicationSpacesModuleFileWriter().write(m, loc);
        return loc;
    }

    /** The spaces the command's _new must hold: the module's and the new partitioner. */
    private List<ApplicationSpace> expected(Path loc) throws IOException {
        ApplicationSpacesModule m = reader.read(loc);
        ApplicationSpace s = m.getApplicationSpace(SPACE);
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(s);
        s.addPartitioner(PartitioningJob.PARTITIONER_NAME, p);
        return List.copyOf(m.getApplicationSpaces());
    }

    private List<ApplicationSpace> spaces(Path folder) throws IOException {
        return List.copyOf(reader.read(folder).getApplicationSpaces());
    }

    /** Runs the command to the end once; returns how long it took from "staging" to its end. */
    private static double calibrate(Path tmp, Path loc) throws Exception {
        Process p = command(tmp, loc);
        long writing = -1;
        try (BufferedReader r = new BufferedReader(new InputStreamReader(p.getErrorStream(), StandardCharsets.UTF_8))) {
            for (String line; (line = r.readLine()) != null; ) {
                if (line.startsWith(WRITING_BEGINS)) {
                    writing = System.nanoTime();
                }
            }
        }
        assertTrue(p.waitFor(300, TimeUnit.SECONDS));
        long end = System.nanoTime();
        assertEquals(0, p.exitValue());
        assertTrue(writing > 0, "the command says when it starts writing _new (\"" + WRITING_BEGINS + "...\")");
        return Math.max((end - writing) / 1e9, 0.05);
    }

    /**
     * Starts the command and kills it (SIGKILL) at a random moment of its writing of _new;
     * returns whether it was still running then.
     */
    private static boolean killWhileWriting(Path tmp, Path loc, Random random, double seconds) throws Exception {
        Process p = command(tmp, loc);
        CountDownLatch writing = new CountDownLatch(1);
        AtomicLong lines = new AtomicLong();
        Thread pump = new Thread(() -> {
            try (BufferedReader r = new BufferedReader(new InputStreamReader(p.getErrorStream(), StandardCharsets.UTF_8))) {
                for (String line; (line = r.readLine()) != null; ) {
                    lines.incrementAndGet();
                    if (line.startsWith(WRITING_BEGINS)) {
                        writing.countDown();
                    }
                }
            } catch (IOException ignored) {
                // killed
            }
        });
        pump.start();
        assertTrue(writing.await(300, TimeUnit.SECONDS), "the command never started writing");
        Thread.sleep((long) (random.nextDouble() * seconds * 1000));
        boolean alive = p.isAlive();
        p.destroyForcibly();
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        pump.join(10_000);
        return alive;
    }

    private static Process command(Path tmp, Path loc) throws IOException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        return new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"), PartitioningJob.class.getName(),
                "--no-png", "-o", tmp.resolve("out").toString(), loc.toString(), SPACE)
                .redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
    }

    /** A run to the end: the new module, and no staging or aside folder anywhere. */
    private void finishAndCheckClean(Path tmp, Path loc, Path newer, List<ApplicationSpace> expected) throws Exception {
        Process p = command(tmp, loc);
        p.getErrorStream().transferTo(java.io.OutputStream.nullOutputStream());
        assertTrue(p.waitFor(300, TimeUnit.SECONDS));
        assertEquals(0, p.exitValue());
        assertEquals(expected, spaces(newer));
        assertEquals(List.of(), AtomicNewModuleTest.hidden(tmp), "no staging folder survives the next run");
        List<Path> working = new ArrayList<>();
        try (Stream<Path> all = Files.walk(newer)) {
            all.filter(f -> f.getFileName().toString().matches("\\..+\\.(new|old|del|tmp|keep)-[0-9a-f]{16}"))
                    .forEach(working::add);
        }
        assertEquals(List.of(), working, "no working folder inside the new module");
    }

    /** Removes {@code newer} and its backups (not its hidden siblings: those are the runs' to clear). */
    private static void clear(Path newer) throws IOException {
        delete(newer);
        for (Path b : AtomicNewModuleTest.backups(newer.getParent())) {
            delete(b);
        }
    }

    private static void delete(Path root) throws IOException {
        macs.ofai.learning.io.IoTestData.deleteTree(root);
    }

    private static void copyTree(Path from, Path to) throws IOException {
        macs.ofai.learning.io.IoTestData.copyTree(from, to);
    }
}
