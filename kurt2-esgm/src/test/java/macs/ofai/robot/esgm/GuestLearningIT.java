package macs.ofai.robot.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import macs.ofai.robot.testing.QemuGuest;
import org.junit.jupiter.api.Test;

/**
 * The robot's learning loop on real SocketCAN: boots the qemu guest of kurt2-jni (vcan0 up) and
 * runs the tests of package {@code macs.ofai.robot.esgm.guest} there. Skipped with the reason and
 * the Debian packages where qemu and the rest are missing, a failure when CI=true.
 */
class GuestLearningIT {

    @Test
    void theLearningLoopRunsOverVcan0InTheQemuGuest() throws Exception {
        QemuGuest.requireTools();
        Path root = Path.of(System.getProperty("macs.root", "..")).toAbsolutePath().normalize();
        Path build = Path.of(System.getProperty("kurt2.build", "target")).toAbsolutePath();
        List<String> cp = new ArrayList<>();
        cp.add(build.resolve("classes").toString());
        cp.add(build.resolve("test-classes").toString());
        cp.addAll(List.of(Files.readString(build.resolve("test-classpath.txt")).trim().split(File.pathSeparator)));
        QemuGuest.Result r = QemuGuest.run(root.resolve("kurt2-jni"), build, cp, "macs.ofai.robot.esgm.guest", 900);
        assertEquals(1, r.succeeded(), "the guest's learning test did not run");
    }
}
