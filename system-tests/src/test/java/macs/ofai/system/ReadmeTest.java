package macs.ofai.system;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;

/** What README.md says a fresh machine needs is what bin/install-test-tools and .ci/run install. */
class ReadmeTest {

    @Test
    void theOptionalPackagesListedAreTheOnesInstalled() throws Exception {
        Path root = Repository.root();
        Process p = new ProcessBuilder(root.resolve("bin/install-test-tools").toString(), "--list")
                .redirectErrorStream(true).start();
        String listed = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        assertEquals(0, p.exitValue(), listed);
        List<String> installed = listed.lines().map(String::strip).filter(l -> !l.isEmpty()).toList();
        String readme = Files.readString(root.resolve("README.md"), StandardCharsets.UTF_8);
        int marker = readme.indexOf("<!-- optional packages");
        assertTrue(marker >= 0, "README names the optional packages");
        String line = readme.substring(marker).lines().filter(l -> l.contains("apt-get install")).findFirst()
                .orElseThrow();
        List<String> documented = Arrays.asList(line.substring(line.indexOf("apt-get install") + 15).strip().split("\\s+"));
        assertEquals(installed, documented, "README's list is bin/install-test-tools --list");
        String ci = Files.readString(root.resolve(".ci/run"), StandardCharsets.UTF_8);
        assertTrue(ci.contains("bin/install-test-tools") && ci.strip().endsWith("bin/test"),
                ".ci/run installs that list and then runs exactly bin/test");
    }
}
