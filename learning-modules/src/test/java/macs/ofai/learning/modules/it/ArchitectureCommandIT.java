package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter;
import macs.ofai.tools.Json;

/**
 * {@code bin/architecture} as a user runs it, on the default deployment in a temporary copy of
 * config/, dtd/ and demo/: up, add the demo's four TrajectorySets, wait on {@code status --json}
 * for the learned partitioner and the affordances, a module killed with kill -9 and restarted, an
 * {@code add} killed half way and run again, and SIGTERM stopping everything.
 */
class ArchitectureCommandIT {

    static final Path BIN = Workspace.root().resolve("bin/architecture");

    /** Runs bin/architecture with the deployment of {@code dir} as a process; returns it started. */
    static Process start(Path dir, int port, Path out, String... args) throws IOException {
        List<String> cmd = new ArrayList<>();
        cmd.add(BIN.toString());
        cmd.add(args[0]);
        cmd.add(dir.resolve("config/deployments/learning.xml").toString());
        cmd.addAll(List.of(args).subList(1, args.length));
        ProcessBuilder pb = new ProcessBuilder(cmd);
        pb.directory(dir.toFile());
        pb.environment().put("MACS_CLASSPATH", System.getProperty("java.class.path"));
        pb.environment().put("MACS_NO_BUILD", "1");
        pb.environment().put("MACS_JAVA_OPTS", "-Dmacs.rmi.registryPort=" + port
                + " -Dmacs.child.jvmOptions=-Xmx256m,-XX:TieredStopAtLevel=1,-XX:+UseSerialGC");
        pb.redirectErrorStream(true);
        pb.redirectOutput(out.toFile());
        return pb.start();
    }

    /** Runs bin/architecture to its end; returns its output. */
    static String run(Path dir, int port, String... args) throws IOException, InterruptedException {
        Path out = Files.createTempFile(dir, "run", ".out");
        Process p = start(dir, port, out, args);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "bin/architecture " + List.of(args) + " did not end");
        String text = Files.readString(out, StandardCharsets.UTF_8);
        assertEquals(0, p.exitValue(), "bin/architecture " + List.of(args) + ":\n" + text);
        return text;
    }

    @SuppressWarnings("unchecked")
    static Map<String, Object> status(Path dir, int port) throws IOException, InterruptedException {
        String text = run(dir, port, "status", "--json");
        String json = text.substring(text.indexOf('{'));
        return (Map<String, Object>) Json.parse(json);
    }

    @SuppressWarnings("unchecked")
    static Map<String, Object> space(Map<String, Object> status, String id) {
        for (Object o : (List<Object>) status.get("applicationSpaces")) {
            Map<String, Object> s = (Map<String, Object>) o;
            if (id.equals(s.get("space"))) {
                return s;
            }
        }
        return null;
    }

    @SuppressWarnings("unchecked")
    static long dsgs(Map<String, Object> status, String space) {
        Map<String, Object> s = space(status, space);
        if (s == null) {
            return -1;
        }
        for (Object o : (List<Object>) s.get("partitioners")) {
            Map<String, Object> p = (Map<String, Object>) o;
            if ("GraphPartitioner".equals(p.get("name"))) {
                return (Long) p.get("dsgs");
            }
        }
        return -1;
    }

    @SuppressWarnings("unchecked")
    static long affordances(Map<String, Object> status, String behaviour) {
        for (Object o : (List<Object>) status.get("repositories")) {
            for (Object b : (List<Object>) ((Map<String, Object>) o).get("behaviours")) {
                Map<String, Object> bm = (Map<String, Object>) b;
                if (behaviour.equals(bm.get("behaviour"))) {
                    return (Long) bm.get("affordances");
                }
            }
        }
        return 0;
    }

    @SuppressWarnings("unchecked")
    static Map<String, Object> module(Map<String, Object> status, String id) {
        for (Object o : (List<Object>) status.get("modules")) {
            Map<String, Object> m = (Map<String, Object>) o;
            if (id.equals(m.get("id"))) {
                return m;
            }
        }
        throw new AssertionError("no module " + id + " in " + status);
    }

    static void awaitStatus(String what, Path dir, int port, Duration limit,
            java.util.function.Predicate<Map<String, Object>> ok) throws IOException, InterruptedException {
        long end = System.nanoTime() + limit.toNanos();
        Map<String, Object> last = null;
        while (System.nanoTime() < end) {
            last = status(dir, port);
            if (ok.test(last)) {
                return;
            }
            Thread.sleep(500);
        }
        throw new AssertionError("timed out after " + limit + " waiting for " + what + "; last status:\n"
                + Json.write(last));
    }

    @SuppressWarnings("unchecked")
    static List<Long> pids(Map<String, Object> status) {
        List<Long> out = new ArrayList<>();
        for (Object o : (List<Object>) status.get("modules")) {
            if (((Map<String, Object>) o).get("pid") instanceof Long pid) {
                out.add(pid);
            }
        }
        return out;
    }

    static void awaitUp(Path log, Process up) throws InterruptedException, IOException {
        long end = System.nanoTime() + Duration.ofSeconds(240).toNanos();
        while (System.nanoTime() < end) {
            String text = Files.readString(log, StandardCharsets.UTF_8);
            if (text.contains(" is up; ENTER")) {
                return;
            }
            if (!up.isAlive()) {
                throw new AssertionError("up ended with status " + up.exitValue() + ":\n" + text);
            }
            Thread.sleep(200);
        }
        throw new AssertionError("up did not come up:\n" + Files.readString(log, StandardCharsets.UTF_8));
    }

    @Test
    void upAddLearnKillRestartAndStop(@TempDir Path dir) throws Exception {
        Workspace.create(dir);
        int port = ModuleProcesses.freePort();
        Path upLog = dir.resolve("up.log");
        Process up = start(dir, port, upLog, "up");
        List<Long> children = List.of();
        try {
            awaitUp(upLog, up);
            String added = run(dir, port, "add", "Action A", dir.resolve("demo/applicationSpacesModules/demo").toString());
            assertTrue(added.contains("4 added, 0 already there, 0 failed"), added);
            awaitStatus("a GraphPartitioner with 2 DSGs and affordances of 'Action A'", dir, port,
                    Duration.ofSeconds(120), s -> dsgs(s, "Action A") == 2 && affordances(s, "Action A") > 0);

            // kill -9 of the ApplicationSpacesModule: restarted, every acknowledged set still there
            Map<String, Object> before = status(dir, port);
            long asm = (Long) module(before, "ApplicationSpacesModule").get("pid");
            ProcessHandle.of(asm).orElseThrow().destroyForcibly();
            awaitStatus("the ApplicationSpacesModule restarted", dir, port, Duration.ofSeconds(120), s -> {
                Map<String, Object> m = module(s, "ApplicationSpacesModule");
                return "up".equals(m.get("state")) && Long.valueOf(1).equals(m.get("restarts"))
                        && !Long.valueOf(asm).equals(m.get("pid"));
            });
            Map<String, Object> after = status(dir, port);
            assertEquals(4L, space(after, "Action A").get("trajectorySets"), Json.write(after));
            assertNotEquals(asm, module(after, "ApplicationSpacesModule").get("pid"));
            children = pids(after);
            assertTrue(children.size() >= 10, "every module has a process: " + children);
        } finally {
            up.destroy(); // SIGTERM
            assertTrue(up.waitFor(180, TimeUnit.SECONDS), "up ended after SIGTERM:\n" + Files.readString(upLog));
        }
        String log = Files.readString(upLog, StandardCharsets.UTF_8);
        assertTrue(log.contains("stopped ApplicationSpacesModule"), log);
        for (long pid : children) {
            assertTrue(ProcessHandle.of(pid).map(h -> !h.isAlive()).orElse(true), "process " + pid + " is gone:\n" + log);
        }
        assertTrue(Files.notExists(dir.resolve("var/run/learning.json")), "the state file is removed");
        ApplicationSpacesModule stored = new ApplicationSpacesModuleFileReader()
                .read(dir.resolve("var/applicationSpacesModules/learned"));
        ApplicationSpace demo = new ApplicationSpacesModuleFileReader().read(dir.resolve("demo/applicationSpacesModules/demo"))
                .getApplicationSpace("Action A");
        ApplicationSpace back = stored.getApplicationSpace("Action A");
        assertEquals(demo.getTrajectorySetIDs(), back.getTrajectorySetIDs());
        for (String id : demo.getTrajectorySetIDs()) {
            assertEquals(demo.getTrajectorySet(id), back.getTrajectorySet(id), "TrajectorySet " + id + " reads back equal");
        }
        assertTrue(back.getPartitioner("GraphPartitioner") != null, "the learned partitioner is stored");

        // up again: the deployment's module resumes the store (ExistingWriterLocation resume)
        Path again = dir.resolve("up-again.log");
        Process second = start(dir, port, again, "up");
        try {
            awaitUp(again, second);
            Map<String, Object> s = status(dir, port);
            assertEquals(4L, space(s, "Action A").get("trajectorySets"), Json.write(s));
            assertEquals(2L, dsgs(s, "Action A"), "the learned partitioner is there again: " + Json.write(s));
        } finally {
            second.destroy();
            assertTrue(second.waitFor(180, TimeUnit.SECONDS), "the second up ended after SIGTERM:\n" + Files.readString(again));
        }
        // logs per run: var/log/learning/<run>/<ID>.log, latest linked; the second run's own log says it resumed
        assertTrue(Files.readString(dir.resolve("var/log/learning/latest/ApplicationSpacesModule.log")).contains("resumed from"),
                "the module says it resumed");
        try (var runs = Files.list(dir.resolve("var/log/learning"))) {
            List<Path> folders = runs.filter(p -> !p.getFileName().toString().equals("latest")).sorted().toList();
            assertEquals(2, folders.size(), "one log folder per run: " + folders);
            assertFalse(Files.readString(folders.get(0).resolve("ApplicationSpacesModule.log")).contains("resumed from"),
                    "the first run's log holds the first run only");
        }
    }

    @Test
    void anAddKilledHalfWayAndRunAgainAddsEverySetOnce(@TempDir Path dir) throws Exception {
        Workspace.create(dir);
        // 300 sets in a stored module of their own
        ApplicationSpacesModule feed = new ApplicationSpacesModule("feed");
        ApplicationSpace space = feed.getOrCreateApplicationSpace("lift");
        for (int i = 0; i < 300; i++) {
            space.addTrajectorySet(TestSets.of(String.format("ts%04d", i), 2, 32));
        }
        Path folder = dir.resolve("feed");
        new ApplicationSpacesModuleFileWriter().write(feed, folder);
        // the learning would start partitioning every 4 sets: keep only the ApplicationSpacesModule
        Path deployment = dir.resolve("config/deployments/learning.xml");
        String text = Files.readString(deployment);
        Files.writeString(deployment, text.replaceAll("  <Module config=\"\\.\\./(?!ApplicationSpacesModuleResume)[^\"]+\"/>\n", ""));
        int port = ModuleProcesses.freePort();
        Path upLog = dir.resolve("up.log");
        Process up = start(dir, port, upLog, "up");
        try {
            awaitUp(upLog, up);
            Path addLog = dir.resolve("add1.log");
            Process add = start(dir, port, addLog, "add", "lift", folder.toString());
            long end = System.nanoTime() + Duration.ofSeconds(120).toNanos();
            while (countLines(addLog, "added TrajectorySet") < 40 && add.isAlive() && System.nanoTime() < end) {
                Thread.sleep(20);
            }
            assertTrue(add.isAlive(), "add still running when stopped:\n" + Files.readString(addLog));
            // SIGTERM (as Ctrl-C): the add says how far it got and how to finish
            add.descendants().forEach(ProcessHandle::destroy);
            add.destroy();
            assertTrue(add.waitFor(30, TimeUnit.SECONDS));
            String stopped = Files.readString(addLog);
            assertTrue(stopped.contains("add interrupted: ") && stopped.contains("run the same command again"), stopped);
            long first = (Long) space(status(dir, port), "lift").get("trajectorySets");
            assertTrue(first > 0 && first < 300, first + " sets after the kill");
            assertTrue(stopped.contains("add interrupted: " + first + " added")
                    || stopped.contains("add interrupted: " + (first - 1) + " added"), first + " sets stored:\n" + stopped);
            // a space the module does not hold, beside one it holds: a typo, asked for rather than made
            Path typoLog = dir.resolve("typo.log");
            Process typo = start(dir, port, typoLog, "add", "lfit", folder.toString());
            assertTrue(typo.waitFor(120, TimeUnit.SECONDS));
            String typoText = Files.readString(typoLog);
            assertEquals(2, typo.exitValue(), typoText);
            assertTrue(typoText.contains("holds no ApplicationSpace 'lfit'") && typoText.contains("[lift]")
                    && typoText.contains("--new-space"), typoText);
            assertEquals(List.of("lift"), ((List<?>) status(dir, port).get("applicationSpaces")).stream()
                    .map(o -> ((Map<?, ?>) o).get("space")).toList(), "nothing made for the typo");
            String again = run(dir, port, "add", "lift", folder.toString());
            assertTrue(again.contains("already there, 0 failed"), again);
            Map<String, Object> s = space(status(dir, port), "lift");
            assertEquals(300L, s.get("trajectorySets"), "every set is there");
            assertEquals(300L, s.get("adds"), "and none was added twice (adds counts every add)");
        } finally {
            up.destroy();
            assertTrue(up.waitFor(180, TimeUnit.SECONDS));
        }
    }

    static long countLines(Path f, String text) throws IOException {
        return Files.exists(f) ? Files.readAllLines(f, StandardCharsets.UTF_8).stream().filter(l -> l.contains(text)).count()
                : 0;
    }
}
