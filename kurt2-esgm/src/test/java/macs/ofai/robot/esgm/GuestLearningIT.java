package macs.ofai.robot.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;

import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileReader;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.robot.esgm.guest.RobotGuestTest;
import macs.ofai.robot.kurt2.behaviour.Behaviour;
import macs.ofai.robot.testing.QemuGuest;
import org.junit.jupiter.api.Test;

/**
 * The robot's learning loop on real SocketCAN: boots the qemu guest of kurt2-jni (vcan0 up) and
 * runs the tests of package {@code macs.ofai.robot.esgm.guest} there (the robot, its ESGM, the
 * monitor and the ApplicationSpacesModule recording onto the shared build folder, candump
 * watching), then partitions the recording here and checks it against the simulator's ground
 * truth (in the emulated guest the partitioning alone took minutes). Skipped with the reason and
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

        // What the guest recorded, partitioned here: each set's partition stands for its ground truth.
        ApplicationSpace space = new ApplicationSpaceFileReader().read(RobotGuestTest.RECORDING.resolve("asm")
                .resolve(Behaviour.DriveForward.NAME));
        assertTrue(space.size() >= RobotGuestTest.DRIVES, space.size() + " drive-forward sets recorded in the guest");
        Map<Long, String> truthAt = new HashMap<>();
        for (String line : Files.readAllLines(RobotGuestTest.RECORDING.resolve(RobotGuestTest.TRUTH))) {
            String[] f = line.split("\t");
            truthAt.put(Long.parseLong(f[0]), f[1]);
        }
        GraphPartitioner p = new GraphPartitioner(Part.POST, ClusteringThresholds.defaults(), Set.of(RobotStreams.BUMPERS,
                RobotStreams.CURRENT_LEFT, RobotStreams.CURRENT_RIGHT, RobotStreams.WHEEL_SPEED_LEFT,
                RobotStreams.WHEEL_SPEED_RIGHT), 2, Set.of());
        p.partition(space);
        Map<Integer, Map<String, Integer>> byPartition = new TreeMap<>();
        for (TrajectorySet s : space.getTrajectorySets()) {
            String truth = truthAt.entrySet().stream().filter(e -> Math.abs(e.getKey() - s.getBeginOfApplication())
                    <= RobotStreams.PERIOD_MS).map(Map.Entry::getValue).findFirst().orElseThrow(() -> new AssertionError(
                    "no drive-forward began at " + s.getBeginOfApplication()));
            byPartition.computeIfAbsent(p.partitionOf(s), k -> new TreeMap<>()).merge(truth, 1, Integer::sum);
        }
        int agree = 0;
        for (var e : byPartition.entrySet()) {
            if (e.getKey() >= 0) {
                agree += e.getValue().values().stream().max(Integer::compare).orElse(0);
            }
        }
        System.out.println("the guest's recording partitioned (learned partition: ground truth counts): " + byPartition);
        assertTrue(agree >= 0.9 * space.size(), "partitions against the ground truth: " + byPartition);
    }
}
