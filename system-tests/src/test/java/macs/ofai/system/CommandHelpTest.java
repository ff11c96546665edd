package macs.ofai.system;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;

/**
 * The bin/ commands' {@code --help} prints the usage and exits 0 without doing anything (no apt-get,
 * no Maven build), an unknown option is named (issue 29, item 4 in part), and bin/affordances passes
 * {@code --tls} on to the query instead of reading it as a question.
 */
class CommandHelpTest {

    record Ran(int status, String out) {
    }

    static Ran run(String... command) throws Exception {
        List<String> cmd = new ArrayList<>(List.of(command));
        cmd.set(0, Repository.root().resolve(cmd.get(0)).toString());
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectErrorStream(true);
        pb.environment().put("JAVA_HOME", System.getProperty("java.home"));
        pb.environment().put("MACS_NO_BUILD", "1");
        Process p = pb.start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), String.join(" ", command) + " did not end");
        return new Ran(p.exitValue(), out);
    }

    @Test
    void helpPrintsTheUsageAndDoesNothingElse() throws Exception {
        for (String c : List.of("bin/install-test-tools", "bin/classpath", "bin/module")) {
            Ran r = run(c, "--help");
            assertEquals(0, r.status(), c + " --help: " + r.out());
            assertTrue(r.out().startsWith("usage: " + c), c + " --help: " + r.out());
            assertFalse(r.out().contains("[INFO]") || r.out().contains("Reading package lists")
                    || r.out().contains("classpath: building"), c + " --help did something: " + r.out());
        }
    }

    @Test
    void everyLauncherAnswersHelpWithoutBuildingAnything() throws Exception {
        for (String c : List.of("bin/test", "bin/PartitioningModule", "bin/ModuleManager", "bin/affordances", "bin/fuzz",
                "bin/architecture")) {
            Ran r = run(c, "--help");
            assertEquals(0, r.status(), c + " --help: " + r.out());
            assertTrue(r.out().contains("usage"), c + " --help: " + r.out());
            assertFalse(r.out().contains("[INFO]") || r.out().contains("building") || r.out().contains("BUILD"),
                    c + " --help built something: " + r.out());
        }
    }

    @Test
    void anUnknownOptionIsNamed() throws Exception {
        for (String c : List.of("bin/install-test-tools", "bin/classpath", "bin/fuzz")) {
            Ran r = run(c, "--bogus");
            assertEquals(2, r.status(), c + ": " + r.out());
            assertTrue(r.out().contains("unknown option '--bogus'"), c + ": " + r.out());
        }
    }

    @Test
    void statusNamesAnUnknownOption() throws Exception {
        Ran r = run("bin/architecture", "status", "--untill", "x");
        assertEquals(2, r.status(), r.out());
        assertTrue(r.out().contains("unknown option '--untill'"), r.out());
    }

    @Test
    void architecturesUsageNamesEveryCommandAndTheDefaultDeployment() throws Exception {
        Ran r = run("bin/architecture", "--help");
        assertEquals(0, r.status(), r.out());
        for (String c : List.of("up", "down", "status", "add", "certs")) {
            assertTrue(r.out().contains("architecture " + c + " "), c + " is missing from the usage:\n" + r.out());
        }
        assertTrue(r.out().contains("[<deployment.xml>]") && r.out().contains("config/deployments/learning.xml"), r.out());
        assertTrue(r.out().contains("--new-space"), r.out());
    }

    @Test
    void theCommandsThemselvesSayNothingOfIncubatorModules() throws Exception {
        // the Vector API is for the modules' kernels: their logs carry the JVM's warning, the commands do not
        for (String[] c : new String[][] {{"bin/architecture", "--help"}, {"bin/architecture", "status", "--untill", "x"},
            {"bin/architecture", "status", "--help"}}) {
            Ran r = run(c);
            assertFalse(r.out().contains("incubator"), String.join(" ", c) + ": " + r.out());
        }
    }

    /**
     * Every Java command (issue 29 item 5, issue 26 item 5): {@code --help} exits 0 with a usage naming
     * every option it takes (the usage comes from the same declaration as the parsing), and an
     * unknown option exits 2 naming it.
     */
    @Test
    void everyJavaCommandsHelpNamesItsOptionsAndAnUnknownOneIsNamed() throws Exception {
        Map<String, List<String>> commands = new LinkedHashMap<>();
        commands.put("macs.ofai.learning.modules.management.ModuleManager",
                List.of("-r", "-c", "--registry", "--tls", "--plain-rmi-on-network"));
        commands.put("macs.ofai.learning.modules.management.DeploymentCertificates",
                List.of("--name", "--days", "--renew", "--valid-from", "--deployment", "--out"));
        commands.put("macs.ofai.learning.partitioning.PartitioningJob", List.of("--output", "--no-png", "--replace"));
        commands.put("macs.ofai.learning.modules.repository.AffordanceQuery",
                List.of("--tls", "--store", "--jdbc", "--user", "--password-file", "--config", "--url", "--behaviour",
                        "--cues"));
        commands.put("macs.ofai.learning.modules.evaluation.AffordanceEvaluation",
                List.of("--store", "--train", "--test", "--behaviour", "--deployment", "--train-labels", "--test-labels",
                        "--json"));
        commands.put("macs.ofai.learning.esgm.simulator.EsgmSimulator",
                List.of("--host", "--port", "--speed", "--outcomes", "--seed", "--script", "--write-script",
                        "--naming-service", "--name", "--history", "--loop", "--tls", "--plain-iiop-on-network"));
        commands.put("macs.ofai.robot.esgm.Kurt2Robot", List.of("--world", "--interface", "--base", "--speed", "--seed",
                "--drives", "--host", "--port", "--history", "--log-applications", "--tls", "--plain-iiop-on-network"));
        commands.put("macs.ofai.robot.esgm.Kurt2Record", List.of("--world", "--out", "--seed", "--drives", "--start"));
        commands.put("macs.ofai.robot.kurt2.Kurt2Drive",
                List.of("--interface", "--geometry", "--speed", "--turn-rate", "--square", "--straight", "--turn", "--watch"));
        commands.put("macs.ofai.robot.kurt2.Kurt2Simulator", List.of("--interface", "--geometry", "--world", "--seconds"));
        for (Map.Entry<String, List<String>> c : commands.entrySet()) {
            Ran help = run("bin/ModuleManager", "--class", c.getKey(), "--help");
            assertEquals(0, help.status(), c.getKey() + " --help: " + help.out());
            assertTrue(help.out().contains("usage: "), c.getKey() + " --help: " + help.out());
            assertFalse(help.out().contains("incubator"), c.getKey() + " --help: " + help.out());
            for (String o : c.getValue()) {
                assertTrue(help.out().contains(o + " ") || help.out().contains(o + "]") || help.out().contains(o + "\n"),
                        c.getKey() + ": " + o + " is missing from its usage:\n" + help.out());
            }
            Ran bogus = run("bin/ModuleManager", "--class", c.getKey(), "--bogus");
            assertEquals(2, bogus.status(), c.getKey() + " --bogus: " + bogus.out());
            assertTrue(bogus.out().contains("unknown option '--bogus'"), c.getKey() + " --bogus: " + bogus.out());
        }
    }

    @Test
    void affordancesPassesTlsOnToTheQuery() throws Exception {
        Ran r = run("bin/affordances", "--tls", "/nonexistent-tls-folder", "--url", "//127.0.0.1:1/Repository", "behaviours");
        assertFalse(r.out().contains("unknown question"), r.out());
        assertTrue(r.out().contains("--tls /nonexistent-tls-folder"), r.out());
    }
}
