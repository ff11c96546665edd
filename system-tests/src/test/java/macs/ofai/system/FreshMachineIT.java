package macs.ofai.system;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code bin/test} on a machine with only the README's prerequisites (a JDK, Graphviz): in a copy
 * of the repository, with a PATH from which socat, xmllint, omniidl, the qemu emulators and
 * can-utils are gone and CI unset, the tests that need those tools skip (they do not error), the
 * run passes, and its summary names each skipped group with the Debian package that would run it.
 * To keep it short it runs only the test classes that use those tools.
 */
class FreshMachineIT {

    /** Programs a fresh machine lacks, and the Debian package each comes from. */
    static final List<String[]> MISSING = List.of(
            new String[] {"xmllint", "libxml2-utils"}, new String[] {"socat", "socat"},
            new String[] {"omniidl", "omniidl"}, new String[] {"qemu-system-x86_64", "qemu-system-x86"});

    static final Set<String> HIDDEN = Set.of("xmllint", "socat", "omniidl", "qemu-system-x86_64", "qemu-system-i386",
            "candump", "cansend", "cangen");

    /** A folder of links to every program on PATH but the hidden ones. */
    static Path strippedPath(Path dir) throws IOException {
        Path bin = Files.createDirectories(dir.resolve("path"));
        for (String d : System.getenv("PATH").split(File.pathSeparator)) {
            Path folder = Path.of(d);
            if (!Files.isDirectory(folder)) {
                continue;
            }
            try (DirectoryStream<Path> ds = Files.newDirectoryStream(folder)) {
                for (Path p : ds) {
                    String name = p.getFileName().toString();
                    if (HIDDEN.contains(name) || name.startsWith("qemu-system") || Files.exists(bin.resolve(name))
                            || !Files.isExecutable(p) || Files.isDirectory(p)) {
                        continue;
                    }
                    Files.createSymbolicLink(bin.resolve(name), p.toAbsolutePath());
                }
            }
        }
        return bin;
    }

    @Test
    void binTestPassesAndNamesTheSkippedGroups(@TempDir Path dir) throws Exception {
        Path copy = Repository.copy(dir.resolve("checkout"));
        Path path = strippedPath(dir);
        List<String> cmd = new ArrayList<>(List.of(copy.resolve("bin/test").toString(), "-o",
                "-pl", "learning-core,esgm-bridge,kurt2-jni", "-am",
                "-Dtest=ReaderAgreesWithTheDtdTest,OmniOrbInteropTest,SickLms200SerialTest,ServoSerialTest",
                "-Dit.test=GuestSocketCanIT", "-Dsurefire.failIfNoSpecifiedTests=false",
                "-Dfailsafe.failIfNoSpecifiedTests=false"));
        ProcessBuilder pb = new ProcessBuilder(cmd).directory(copy.toFile()).redirectErrorStream(true);
        pb.environment().remove("CI");
        pb.environment().put("PATH", path.toString());
        pb.environment().put("JAVA_HOME", System.getProperty("java.home"));
        Path log = dir.resolve("bin-test.log");
        pb.redirectOutput(log.toFile());
        Process p = pb.start();
        boolean ended = p.waitFor(25, TimeUnit.MINUTES);
        String out = Files.readString(log, StandardCharsets.UTF_8);
        String tail = out.substring(Math.max(0, out.length() - 6000));
        assertTrue(ended, "bin/test did not end:\n" + tail);
        assertEquals(0, p.exitValue(), "bin/test failed on a machine without the optional tools:\n" + tail);
        int summary = out.lastIndexOf("bin/test: skipped test groups");
        assertTrue(summary >= 0, "bin/test names the skipped groups:\n" + tail);
        String groups = out.substring(summary);
        for (String[] m : MISSING) {
            assertTrue(groups.contains(m[1]), "the summary names " + m[1] + " (for " + m[0] + "):\n" + groups);
        }
        assertTrue(!out.contains("Tests in error") && !out.contains("<<< ERROR!"), "no test errors:\n" + tail);
    }
}
