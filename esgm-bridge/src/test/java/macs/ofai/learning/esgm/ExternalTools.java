package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.fail;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Assumptions;

/** External tools a test needs: missing ones fail the test under CI=true, and skip it otherwise. */
final class ExternalTools {
    private ExternalTools() {
    }

    static Path onPath(String tool) {
        String path = System.getenv("PATH");
        if (path != null) {
            for (String dir : path.split(File.pathSeparator)) {
                Path p = Path.of(dir, tool);
                if (Files.isExecutable(p)) {
                    return p;
                }
            }
        }
        return null;
    }

    /** Fails (CI) or skips the test when {@code present} is false. */
    static void require(boolean present, String what, String install) {
        if (present) {
            return;
        }
        String m = what + " is missing (Debian package " + install + "; esgm-bridge/ci/packages lists them all)";
        if ("true".equals(System.getenv("CI"))) {
            fail(m);
        }
        Assumptions.abort(m);
    }
}
