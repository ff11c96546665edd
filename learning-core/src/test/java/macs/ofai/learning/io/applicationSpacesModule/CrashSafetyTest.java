package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileWriter;

/**
 * A writer killed (SIGKILL) in the middle of incremental writes leaves a module that reads cleanly:
 * every set is absent or complete, every set reported stored is there, the replaced set is one of
 * its versions; leftovers of a crash are invisible and cleaned up by the next writer.
 */
class CrashSafetyTest {
    private final ApplicationSpacesModuleFileReader reader = new ApplicationSpacesModuleFileReader();

    @Test
    void killedWriterLeavesAReadableModule(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Random random = new Random(7);
        int stored = 0;
        for (int round = 0; round < 3; round++) {
            Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"),
                    CrashWriterMain.class.getName(), folder.toString()).redirectErrorStream(true).start();
            AtomicInteger lastStored = new AtomicInteger(-1);
            AtomicInteger lastReplaced = new AtomicInteger(-1);
            StringBuilder output = new StringBuilder();
            Thread pump = new Thread(() -> {
                try (BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
                    for (String line; (line = r.readLine()) != null; ) {
                        if (line.startsWith("stored set ")) {
                            lastStored.set(Integer.parseInt(line.substring("stored set ".length())));
                        } else if (line.startsWith("replaced ")) {
                            lastReplaced.set(Integer.parseInt(line.substring("replaced ".length())));
                        } else {
                            synchronized (output) {
                                output.append(line).append('\n');
                            }
                        }
                    }
                } catch (Exception ignored) {
                    // the process was killed
                }
            });
            pump.start();
            // Let it store a few sets, then kill it at a random moment of a write.
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
            int target = stored + 3 + random.nextInt(4);
            while (lastStored.get() < target && p.isAlive() && System.nanoTime() < deadline) {
                Thread.sleep(5);
            }
            Thread.sleep(random.nextInt(40));
            assertTrue(p.isAlive(), "the writer died by itself: " + output);
            p.destroyForcibly();
            assertTrue(p.waitFor(30, TimeUnit.SECONDS));
            pump.join(10_000);
            int acknowledged = lastStored.get();
            assertTrue(acknowledged >= target, "writer too slow: " + acknowledged + " " + output);

            ApplicationSpacesModule back = reader.read(folder);
            ApplicationSpace space = back.getApplicationSpace(CrashWriterMain.SPACE);
            assertNotNull(space);
            for (int i = 0; i <= acknowledged; i++) {
                TrajectorySet expected = CrashWriterMain.set(i);
                assertEquals(expected, space.getTrajectorySet(expected.getID()), "acknowledged set " + i);
            }
            for (TrajectorySet s : space.getTrajectorySets()) {
                if (s.getID().equals(CrashWriterMain.REPLACED)) {
                    boolean oneVersion = false;
                    for (int v = 0; v <= acknowledged + 1; v++) {
                        oneVersion |= CrashWriterMain.replaced(v).equals(s);
                    }
                    assertTrue(oneVersion, "the replaced set is one complete version of those written");
                } else {
                    int i = Integer.parseInt(s.getID().substring("set ".length()));
                    assertEquals(CrashWriterMain.set(i), s, "set " + i + " is complete");
                }
            }
            if (lastReplaced.get() >= 0) {
                assertNotNull(space.getTrajectorySet(CrashWriterMain.REPLACED), "a replaced set never vanishes");
            }
            stored = acknowledged + 1;
        }
    }

    @Test
    void leftoversOfACrashAreInvisibleAndRecovered(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        ApplicationSpacesModuleFileWriter writer = new ApplicationSpacesModuleFileWriter();
        TrajectorySet a = IoTestData.set("a", List.of(IoTestData.doubles("c", 0, 10, 1)), null, null);
        TrajectorySet b = IoTestData.set("b", List.of(IoTestData.doubles("c", 0, 10, 2)), null, null);
        writer.writeTrajectorySet("s", a, folder);
        writer.writeTrajectorySet("s", b, folder);
        Path space = folder.resolve("s");
        // A writer died half-way through staging a new set: a partial hidden folder.
        Path partial = space.resolve(".c.new-0123456789abcdef");
        Files.createDirectories(partial.resolve("c"));
        Files.writeString(partial.resolve("c/trajectory.xml"), "<?xml version=\"1.0\"?>\n<GenericTraj");
        // A writer died between renaming set b aside and renaming its replacement in.
        Files.move(space.resolve("b"), space.resolve(".b.old-00000000000000ff"));
        // A writer died while deleting a removed set.
        Path deleting = space.resolve(".z.del-0000000000000001");
        Files.createDirectories(deleting.resolve("half"));

        ApplicationSpacesModule back = reader.read(folder);
        assertEquals(List.of("a", "b"), List.copyOf(back.getApplicationSpace("s").getTrajectorySetIDs()));
        assertEquals(b, back.getApplicationSpace("s").getTrajectorySet("b"));

        // The next writer puts b back and removes the rest.
        ApplicationSpaceFileWriter.recover(space);
        try (Stream<Path> l = Files.list(space)) {
            assertEquals(List.of("a", "b"), l.map(p -> p.getFileName().toString()).sorted().toList());
        }
        assertEquals(b, reader.read(folder).getApplicationSpace("s").getTrajectorySet("b"));
        assertFalse(Files.exists(partial));
    }
}
