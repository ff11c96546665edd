package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;

/**
 * Concurrent single-set writes through one writer share their forces (group commit) and lose
 * nothing: in process, every set written by eight threads at once is stored complete; killed
 * with SIGKILL while eight threads write (separate JVM), every set acknowledged before the kill is
 * there, complete, and the module reads cleanly.
 */
class GroupCommitTest {
    private final ApplicationSpacesModuleFileReader reader = new ApplicationSpacesModuleFileReader();

    @Test
    void eightThreadsWritingAtOnceStoreEverySetComplete(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        ApplicationSpacesModuleFileWriter w = new ApplicationSpacesModuleFileWriter();
        ExecutorService pool = Executors.newFixedThreadPool(8);
        List<Future<?>> done = new ArrayList<>();
        for (int t = 0; t < 8; t++) {
            int thread = t;
            done.add(pool.submit(() -> {
                for (int i = 0; i < 20; i++) {
                    w.writeTrajectorySet(CrashWriterMain.SPACE, GroupCrashWriterMain.set(thread, i), folder);
                }
                return null;
            }));
        }
        for (Future<?> f : done) {
            f.get();
        }
        pool.shutdown();
        ApplicationSpace space = reader.read(folder).getApplicationSpace(CrashWriterMain.SPACE);
        assertEquals(160, space.size());
        for (int t = 0; t < 8; t++) {
            for (int i = 0; i < 20; i++) {
                TrajectorySet expected = GroupCrashWriterMain.set(t, i);
                assertEquals(expected, space.getTrajectorySet(expected.getID()));
            }
        }
    }

    @Test
    void killedWhileEightThreadsWriteLosesNothingAcknowledged(@TempDir Path dir) throws Exception {
        int n = killRounds(dir.resolve("module"), new Random(5));
        System.out.println("GroupCommitTest: " + n + " acknowledged sets from 8 threads over 3 kills");
    }

    /**
     * As above with journals of about three sets each: the kills fall among journals closed,
     * checkpointed and reused (a spare renamed to the next journal, its old records overwritten).
     */
    @Test
    void killedWhileJournalsAreCheckpointedAndReusedLosesNothingAcknowledged(@TempDir Path dir) throws Exception {
        int n = killRounds(dir.resolve("module"), new Random(6), "-Dmacs.storage.journalBytes=1000000");
        System.out.println("GroupCommitTest: " + n + " acknowledged sets over 3 kills, journals of 1 MB reused");
    }

    /**
     * Three rounds of a writer JVM (with {@code jvmOptions}) killed at a random moment, each
     * followed by checking that every set acknowledged so far reads back complete; returns how
     * many were acknowledged.
     */
    private int killRounds(Path folder, Random random, String... jvmOptions) throws Exception {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Set<String> acknowledged = ConcurrentHashMap.newKeySet();
        for (int round = 0; round < 3; round++) {
            List<String> command = new ArrayList<>(List.of(java));
            command.addAll(List.of(jvmOptions));
            command.addAll(List.of("-cp", System.getProperty("java.class.path"),
                    GroupCrashWriterMain.class.getName(), folder.toString(), "8"));
            Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
            StringBuilder output = new StringBuilder();
            int before = acknowledged.size();
            Thread pump = new Thread(() -> {
                try (BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
                    for (String line; (line = r.readLine()) != null; ) {
                        if (line.startsWith("stored ")) {
                            acknowledged.add(line.substring("stored ".length()));
                        } else {
                            synchronized (output) {
                                output.append(line).append('\n');
                            }
                        }
                    }
                } catch (Exception ignored) {
                    // killed
                }
            });
            pump.start();
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(120);
            int target = before + 40 + random.nextInt(40);
            while (acknowledged.size() < target && p.isAlive() && System.nanoTime() < deadline) {
                Thread.sleep(5);
            }
            Thread.sleep(random.nextInt(30));
            assertTrue(p.isAlive(), "the writer died by itself: " + output);
            p.destroyForcibly();
            assertTrue(p.waitFor(30, TimeUnit.SECONDS));
            pump.join(10_000);
            assertTrue(acknowledged.size() >= target, "writer too slow: " + acknowledged.size() + " " + output);

            ApplicationSpace space = reader.read(folder).getApplicationSpace(CrashWriterMain.SPACE);
            assertNotNull(space);
            for (String id : acknowledged) {
                int thread = Integer.parseInt(id.substring(1, 3));
                int i = Integer.parseInt(id.substring(4));
                assertEquals(GroupCrashWriterMain.set(thread, i), space.getTrajectorySet(id), "acknowledged " + id);
            }
            for (TrajectorySet s : space.getTrajectorySets()) {
                int thread = Integer.parseInt(s.getID().substring(1, 3));
                int i = Integer.parseInt(s.getID().substring(4));
                assertEquals(GroupCrashWriterMain.set(thread, i), s, "a stored set is complete: " + s.getID());
            }
        }
        return acknowledged.size();
    }
}
