package macs.ofai.robot.kurt2;

import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

import macs.ofai.robot.testing.RequiredTools;
import org.junit.jupiter.api.Test;

/**
 * The packaged jar loads its shim with no library path set: a separate JVM with only the jar (and
 * learning-core and SLF4J) on its class path runs the simulator command on vcan0, which reaches the kernel and
 * fails there with errno (EAFNOSUPPORT on a kernel without CAN), not with an UnsatisfiedLinkError.
 */
class PackagedJarIT {

    @Test
    void theJarLoadsItsShim() throws Exception {
        RequiredTools.requireShim();
        Path jar = Path.of(System.getProperty("kurt2.jar", "target/kurt2-jni.jar"));
        assertTrue(Files.isRegularFile(jar), "no packaged jar at " + jar);
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        boolean can = Files.exists(Path.of("/proc/net/can"));
        String iface = can ? "nosuchcan7" : "vcan0";
        // Only the jar and its dependencies learning-core and SLF4J: not target/classes, whose copy of the shim would hide a packaging fault.
        Path cpFile = Path.of(System.getProperty("kurt2.build", "target"), "test-classpath.txt");
        StringBuilder cp = new StringBuilder(jar.toString());
        for (String e : Files.readString(cpFile).trim().split(File.pathSeparator)) {
            if (e.contains("learning-core") || e.contains("slf4j")) {
                cp.append(File.pathSeparator).append(e);
            }
        }
        Process p = new ProcessBuilder(java, "--enable-native-access=ALL-UNNAMED", "-Djava.library.path=/nonexistent",
                "-cp", cp.toString(),
                "macs.ofai.robot.kurt2.Kurt2Simulator", "--interface", iface, "--seconds", "0")
                .redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        assertNotEquals(0, p.exitValue(), out);
        assertTrue(!out.contains("UnsatisfiedLinkError"), "the shim did not load from the jar:\n" + out);
        String expected = can ? "ENODEV" : "EAFNOSUPPORT";
        assertTrue(out.contains("CanException") && out.contains(expected), "expected " + expected + ":\n" + out);
        List<String> lines = out.lines().filter(l -> l.contains("CanException")).toList();
        System.out.println("packaged jar on " + iface + ": " + lines.get(0));
    }
}
