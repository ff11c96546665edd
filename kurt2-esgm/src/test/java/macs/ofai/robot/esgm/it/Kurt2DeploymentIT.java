package macs.ofai.robot.esgm.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.modules.repository.AffordanceQuery;
import macs.ofai.tools.Json;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code bin/architecture up config/deployments/kurt2-sim.xml} as a user runs it, in a temporary
 * copy of config/, dtd/ and the world: the robot program, its monitor and the whole learning
 * architecture, each in its own JVM; the robot explores until it has applied drive-forward
 * {@value #DRIVES} times (the copy runs it at 50 times real time instead of 20, for 150 drives
 * instead of 300, partitions each space at its 150th new set instead of every 50th, on free
 * ports), and the test waits on {@code status --json} until the
 * drive-forward space is partitioned on all of them and the repository holds its affordances, one
 * with a cue on a front range sensor. {@code bin/affordances evaluate} then scores the stored
 * affordances on a held-out recording of another seed and start pose against the simulator's
 * truth, beside the majority answer and 1-NN (the training truth from
 * {@code var/kurt2-applications.tsv}). SIGTERM then stops every process it started.
 */
class Kurt2DeploymentIT {
    static final int DRIVES = 150;
    static final Path ROOT = Path.of(System.getProperty("macs.root", "..")).toAbsolutePath().normalize();

    private static void copyTree(Path from, Path to) throws IOException {
        try (Stream<Path> s = Files.walk(from)) {
            for (Path p : s.toList()) {
                Path t = to.resolve(from.relativize(p).toString());
                if (Files.isDirectory(p)) {
                    Files.createDirectories(t);
                } else {
                    Files.copy(p, t);
                }
            }
        }
    }

    private static void replace(Path file, String from, String to) throws IOException {
        String text = Files.readString(file);
        assertTrue(text.contains(from), file + " has no '" + from + "'");
        Files.writeString(file, text.replace(from, to));
    }

    private static ProcessBuilder architecture(Path dir, int registry, String... args) {
        List<String> cmd = new ArrayList<>();
        cmd.add(ROOT.resolve("bin/architecture").toString());
        cmd.add(args[0]);
        cmd.add(dir.resolve("config/deployments/kurt2-sim.xml").toString());
        cmd.addAll(List.of(args).subList(1, args.length));
        ProcessBuilder pb = new ProcessBuilder(cmd).directory(dir.toFile()).redirectErrorStream(true);
        pb.environment().put("MACS_CLASSPATH", System.getProperty("java.class.path"));
        // The partitioning module holds the whole space: 384 MB was too little for 300 sets (full GCs for
        // minutes). The children log at INFO, as a user's do (the test class path's simplelogger says warn).
        pb.environment().put("MACS_JAVA_OPTS", "-Dmacs.rmi.registryPort=" + registry
                + " -Dmacs.child.jvmOptions=-Xmx768m,-XX:TieredStopAtLevel=1,-XX:+UseSerialGC,"
                + "-Dorg.slf4j.simpleLogger.defaultLogLevel=info");
        return pb;
    }

    private static String run(Path dir, int registry, String... args) throws Exception {
        Process p = architecture(dir, registry, args).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "bin/architecture " + List.of(args) + " did not end");
        assertEquals(0, p.exitValue(), "bin/architecture " + List.of(args) + ":\n" + out);
        return out;
    }

    /** The repository's drive-forward affordances, read from its store as a planner would. */
    private static String affordances(Path dir) throws Exception {
        Process q = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-cp",
                System.getProperty("java.class.path"), "macs.ofai.learning.modules.repository.AffordanceQuery",
                "--store", dir.resolve("var/affordanceRepositoryKurt2").toString(), "list", "drive-forward")
                .redirectErrorStream(true).start();
        String list = new String(q.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(q.waitFor(60, TimeUnit.SECONDS));
        return list;
    }

    /** Whether an affordance of the listing has a cue event on the ultrasound or a front infrared sensor. */
    private static boolean frontCue(String list) {
        return list.lines().map(l -> l.split("\t")).anyMatch(f -> f.length > 5 && f[0].startsWith("drive-forward/")
                && (f[5].contains("ultrasound front") || f[5].contains("IR left front") || f[5].contains("IR right front")));
    }

    @SuppressWarnings("unchecked")
    @Test
    @Timeout(1800)
    void theDeploymentLearnsTraversability(@TempDir Path dir) throws Exception {
        copyTree(ROOT.resolve("config"), dir.resolve("config"));
        copyTree(ROOT.resolve("dtd"), dir.resolve("dtd"));
        copyTree(ROOT.resolve("kurt2-jni/worlds"), dir.resolve("kurt2-jni/worlds"));
        int registry = EsgmSimulator.freePort("127.0.0.1");
        int esgm = EsgmSimulator.freePort("127.0.0.1");
        Path deployment = dir.resolve("config/deployments/kurt2-sim.xml");
        replace(deployment, "<Arg>20</Arg>", "<Arg>50</Arg>");
        replace(deployment, "<Arg>300</Arg>", "<Arg>" + DRIVES + "</Arg>");
        // Partitioned once all drives are in: "every 50 new sets" drifts (51, 105, then 155 > 150 never came).
        replace(dir.resolve("config/PartitioningControlModuleKurt2.xml"), "<Parameter name=\"Threshold\">50</Parameter>",
                "<Parameter name=\"Threshold\">" + DRIVES + "</Parameter>");
        replace(deployment, "ready=\"port:20571\"", "ready=\"port:" + esgm + "\"");
        replace(deployment, "<Arg>--world</Arg>", "<Arg>--port</Arg>\n    <Arg>" + esgm + "</Arg>\n    <Arg>--world</Arg>");
        replace(dir.resolve("config/BehaviourMonitoringModuleESGMKurt2.xml"), "127.0.0.1:20571", "127.0.0.1:" + esgm);

        Path log = dir.resolve("up.log");
        Process up = architecture(dir, registry, "up").redirectOutput(log.toFile()).start();
        List<Long> children = new ArrayList<>();
        try {
            Map<String, Object> space = null;
            long affordances = 0;
            String list = "";
            long deadline = System.currentTimeMillis() + 20 * 60_000;
            while (System.currentTimeMillis() < deadline && up.isAlive()) {
                Thread.sleep(5000);
                String text;
                try {
                    text = run(dir, registry, "status", "--json");
                } catch (AssertionError e) {
                    continue; // not up yet
                }
                Map<String, Object> status = (Map<String, Object>) Json.parse(text.substring(text.indexOf('{')));
                children.clear();
                for (Object o : (List<Object>) status.get("modules")) {
                    if (((Map<String, Object>) o).get("pid") instanceof Long pid) {
                        children.add(pid);
                    }
                }
                space = null;
                for (Object o : (List<Object>) status.get("applicationSpaces")) {
                    if ("drive-forward".equals(((Map<String, Object>) o).get("space"))) {
                        space = (Map<String, Object>) o;
                    }
                }
                affordances = 0;
                for (Object r : (List<Object>) status.get("repositories")) {
                    for (Object b : (List<Object>) ((Map<String, Object>) r).getOrDefault("behaviours", List.of())) {
                        if ("drive-forward".equals(((Map<String, Object>) b).get("behaviour"))) {
                            affordances = (Long) ((Map<String, Object>) b).get("affordances");
                        }
                    }
                }
                // The control module partitions when DRIVES new sets are there.
                List<Object> partitioners = space == null ? List.of() : (List<Object>) space.get("partitioners");
                boolean learned = !partitioners.isEmpty()
                        && (Long) ((Map<String, Object>) partitioners.get(0)).getOrDefault("sets", 0L) >= DRIVES;
                if (learned && affordances > 0) {
                    list = affordances(dir);
                    if (frontCue(list)) {
                        break;
                    }
                }
            }
            assertTrue(space != null && (Long) space.get("trajectorySets") >= DRIVES, "drive-forward: " + space + "\n"
                    + Files.readString(log));
            assertTrue(affordances > 0, "no drive-forward affordances in the repository: " + space);
            Map<String, Object> partitioner = (Map<String, Object>) ((List<Object>) space.get("partitioners")).get(0);
            assertTrue((Long) partitioner.get("dsgs") >= 3, "DSGs of drive-forward: " + partitioner);
            System.out.println("the robot's drive-forward affordances:\n" + list);
            assertTrue(frontCue(list), "no affordance has a cue on a front range sensor:\n" + list);
            foreseeAHeldOutRecording(dir);
        } finally {
            up.destroy(); // SIGTERM: the supervisor stops everything in reverse order
            assertTrue(up.waitFor(120, TimeUnit.SECONDS), "bin/architecture up did not stop on SIGTERM");
        }
        for (long pid : children) {
            assertTrue(ProcessHandle.of(pid).map(h -> !h.isAlive()).orElse(true), "process " + pid + " outlived the deployment");
        }
        assertTrue(Files.readString(dir.resolve("var/log/kurt2-sim/latest/Kurt2Robot.log")).contains(DRIVES + " drive-forward applications"),
                "the robot's log");
    }

    /**
     * The deployment's affordances foresee a held-out recording of another seed from another start
     * pose (Kurt2Record): {@code bin/affordances evaluate --store … --train … --train-labels
     * var/kurt2-applications.tsv --test … --json}, the user's command in its own process, beside
     * the majority answer and 1-NN.
     */
    private static void foreseeAHeldOutRecording(Path dir) throws Exception {
        Path heldOut = dir.resolve("held-out");
        macs.ofai.robot.esgm.Kurt2Record.record(new macs.ofai.robot.esgm.Kurt2Record.Settings(
                dir.resolve("kurt2-jni/worlds/traversability.world"), heldOut, 3, 150, new double[] {2.0, 6.0, Math.toRadians(-45)}));
        List<String> command = List.of(ROOT.resolve("bin/affordances").toString(), "evaluate", "--store",
                dir.resolve("var/affordanceRepositoryKurt2").toString(), "--train",
                dir.resolve("var/applicationSpacesModules/kurt2").toString(), "--train-labels",
                dir.resolve("var/kurt2-applications.tsv").toString(), "--test", heldOut.toString(), "--deployment",
                dir.resolve("config/deployments/kurt2-sim.xml").toString(), "--json");
        ProcessBuilder pb = new ProcessBuilder(command).redirectError(ProcessBuilder.Redirect.INHERIT);
        pb.environment().put("MACS_CLASSPATH", System.getProperty("java.class.path"));
        Process q = pb.start();
        String json = new String(q.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(q.waitFor(300, TimeUnit.SECONDS), "bin/affordances evaluate did not end");
        assertEquals(0, q.exitValue(), "bin/affordances evaluate: " + json);
        Map<String, Object> r = macs.ofai.robot.esgm.HeldOutEvaluation.read(json);
        System.out.println("the deployment's affordances on a held-out recording (seed 3, another start): "
                + macs.ofai.robot.esgm.HeldOutEvaluation.summary(r));
        macs.ofai.robot.esgm.HeldOutEvaluation.assertForesees(r);
    }
}
