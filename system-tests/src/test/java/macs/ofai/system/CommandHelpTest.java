package macs.ofai.system;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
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

    @Test
    void affordancesPassesTlsOnToTheQuery() throws Exception {
        Ran r = run("bin/affordances", "--tls", "/nonexistent-tls-folder", "--url", "//127.0.0.1:1/Repository", "behaviours");
        assertFalse(r.out().contains("unknown question"), r.out());
        assertTrue(r.out().contains("--tls /nonexistent-tls-folder"), r.out());
    }
}
