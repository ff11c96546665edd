package macs.ofai.robot.kurt2;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import macs.ofai.robot.testing.QemuGuest;
import org.junit.jupiter.api.Test;

/**
 * Real SocketCAN: boots Debian's own kernel under qemu (ci/guest-run.sh, recipes/socketcan-qemu.md)
 * with vcan0 up and runs the guest-side tests of package {@code macs.ofai.robot.kurt2.guest} there
 * with the JUnit Platform Console Standalone runner ({@link QemuGuest}); fails when any of them
 * fails or too few ran. Needs qemu-system-x86 and busybox-static (and can-utils in the host root
 * the guest shares), and the shim (gcc): skipped with the reason and the packages when they are
 * missing, a failure when CI=true.
 */
class GuestSocketCanIT {

    @Test
    void socketCanTestsPassInTheQemuGuest() throws Exception {
        QemuGuest.requireTools();
        Path basedir = Path.of(System.getProperty("kurt2.basedir", ".")).toAbsolutePath();
        Path build = Path.of(System.getProperty("kurt2.build", "target")).toAbsolutePath();
        List<String> cp = new ArrayList<>();
        cp.add(build.resolve("classes").toString());
        cp.add(build.resolve("test-classes").toString());
        cp.addAll(List.of(Files.readString(build.resolve("test-classpath.txt")).trim().split(File.pathSeparator)));
        QemuGuest.Result r = QemuGuest.run(basedir, build, cp, "macs.ofai.robot.kurt2.guest", 300);
        assertTrue(r.succeeded() >= 13, "only " + r.succeeded() + " guest tests ran");
    }
}
