package macs.ofai.robot.testing;

import static org.junit.jupiter.api.Assertions.fail;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Assumptions;

/**
 * The optional tools kurt2-jni's tests need, and the honest skip: a missing tool aborts the test
 * (JUnit assumption) with the reason and the Debian package that would run it, or fails it under
 * {@code CI=true}, where everything in {@code kurt2-jni/ci/packages} is installed.
 */
public final class RequiredTools {
    private RequiredTools() {
    }

    /** A program and the Debian package that has it. */
    public record Tool(String program, String debianPackage) {
    }

    /** Whether {@code program} is an executable in a directory of PATH. */
    public static boolean onPath(String program) {
        String path = System.getenv().getOrDefault("PATH", "/usr/bin:/bin");
        for (String dir : path.split(File.pathSeparator)) {
            if (!dir.isEmpty() && Files.isExecutable(Path.of(dir, program))) {
                return true;
            }
        }
        return false;
    }

    /**
     * Skips (or under CI=true fails) the test when a tool is missing.
     *
     * @param what  what needs the tools, e.g. "the serial tests"
     * @param tools the programs and their packages
     */
    public static void require(String what, Tool... tools) {
        List<String> missing = new ArrayList<>();
        for (Tool t : tools) {
            if (!onPath(t.program())) {
                missing.add(t.program() + " (Debian package " + t.debianPackage() + ")");
            }
        }
        if (!missing.isEmpty()) {
            unavailable(what + " cannot run without " + String.join(", ", missing));
        }
    }

    /** Skips (or under CI=true fails) a test that needs the SocketCAN shim when the build could not make it. */
    public static void requireShim() {
        if (RequiredTools.class.getResource("/native/linux-x86_64/libkurt2can.so") == null) {
            unavailable("the SocketCAN shim was not built: gcc or the C headers were missing at build time"
                    + " (Debian packages gcc, libc6-dev)");
        }
    }

    /** Aborts the test with {@code reason}, or fails it under CI=true. */
    public static void unavailable(String reason) {
        String m = reason + "; install the Debian packages named to run it (kurt2-jni/ci/packages lists them all)";
        if ("true".equals(System.getenv("CI"))) {
            fail(m);
        }
        Assumptions.abort(m);
    }
}
