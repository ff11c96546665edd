package macs.ofai.robot.esgm.guest;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.esgm.BehaviourMonitoringModuleESGM;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.robot.esgm.RobotEsgmServer;
import macs.ofai.robot.esgm.RobotStreams;
import macs.ofai.robot.esgm.SimulatedRobot;
import macs.ofai.robot.kurt2.behaviour.Behaviour;
import macs.ofai.robot.kurt2.world.World;
import macs.ofai.tools.ParameterProvider;
import org.junit.jupiter.api.Test;

/**
 * In the qemu guest: the robot's learning loop with the board simulator and the driver on two
 * sockets of vcan0 (every frame through the kernel), candump watching the bus, the robot's ESGM,
 * the BehaviourMonitoringModuleESGM and an ApplicationSpacesModule over RMI; a shorter run (15
 * drive-forward applications) than the host's, recorded to the shared build folder with the
 * simulator's ground truth; GuestLearningIT partitions it on the host afterwards. The guest runs simulated
 * time at about real time (every frame through the emulated kernel), so the run is short, and the
 * exploration's seed is one whose first 15 drives end free, blocked and pushed a carton (12, 2, 1
 * by the simulator's ground truth, in-process as over vcan0): all three outcomes to partition.
 */
public class RobotGuestTest {
    public static final int DRIVES = 15;
    /** Where the recording goes: the ApplicationSpacesModule's store (asm/) and the drives' ground truth, on the shared build folder. */
    public static final Path RECORDING = Path.of(System.getProperty("macs.root", "..")).toAbsolutePath().normalize()
            .resolve("kurt2-esgm/target/guest-run/recording");
    /** The ground truth file in {@link #RECORDING}: a line per drive-forward, begin ms TAB outcome. */
    public static final String TRUTH = "drive-forward-truth.tsv";
    static final long SEED = 11;

    @Test
    void theLoopRunsOverVcan0AndCandumpSeesTheDriver() throws Exception {
        assumeTrue("1".equals(System.getenv("KURT2_GUEST")), "runs only in the qemu guest (GuestLearningIT)");
        System.setProperty("java.rmi.server.hostname", "127.0.0.1");
        Path world = Path.of(System.getProperty("macs.root", "..")).resolve("kurt2-jni/worlds/traversability.world");
        Files.createDirectories(RECORDING);
        List<String> dump = new ArrayList<>();
        Process candump = new ProcessBuilder("candump", "-L", "vcan0,001:7FF").redirectErrorStream(true).start();
        Thread reader = new Thread(() -> {
            try (BufferedReader r = new BufferedReader(new InputStreamReader(candump.getInputStream(), StandardCharsets.UTF_8))) {
                for (String l; (l = r.readLine()) != null; ) {
                    synchronized (dump) {
                        dump.add(l);
                    }
                }
            } catch (java.io.IOException e) {
                // candump ended
            }
        });
        reader.setDaemon(true);
        reader.start();
        Thread.sleep(500);

        int port = EsgmSimulator.freePort("127.0.0.1");
        Registry registry = RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", port));
        ApplicationSpacesModule asm = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "guest",
                "ModuleLocationWriter", RECORDING.resolve("asm").toString(), "MediatypeWriter", "filesystem",
                "ApplicationSpacesModuleWriterPackage", "DEFAULT"), "ApplicationSpacesModule"));
        registry.rebind("ApplicationSpacesModule", RmiEndpoints.export(asm, "127.0.0.1"));
        String asmUrl = "//127.0.0.1:" + port + "/ApplicationSpacesModule";
        List<SimulatedRobot.Applied> drives;
        long wall0 = System.nanoTime();
        try (SimulatedRobot robot = SimulatedRobot.onInterface("vcan0", World.read(world), SEED, 30_000,
                System.currentTimeMillis()).maxBacklog(2000);
                RobotEsgmServer server = RobotEsgmServer.start(robot.esgm(), "127.0.0.1", 0)) {
            BehaviourMonitoringModuleESGM monitor = new BehaviourMonitoringModuleESGM(ParameterProvider.of(Map.of(
                    "ESGM", server.corbaloc(), "ApplicationSpacesModuleInterface", asmUrl, "PreApplicationLength", "1000",
                    "PostApplicationLength", "1000", "PullInterval", "20", "ReplyTimeout", "10000", "ConnectTimeout", "10000"),
                    "BehaviourMonitoringModule"));
            ApplicationSpacesModuleInterface stub = RmiEndpoints.ModuleURL.parse(asmUrl).lookup(ApplicationSpacesModuleInterface.class);
            try {
                assertTrue(robot.run(() -> robot.applied(Behaviour.DriveForward.NAME) >= DRIVES, 3600_000L, 0));
                robot.runFor(3000, 0);
                long deadline = System.currentTimeMillis() + 300_000;
                while (stub.getNumberOfTrajectorySets(Behaviour.DriveForward.NAME) < DRIVES
                        && System.currentTimeMillis() < deadline) {
                    Thread.sleep(200);
                }
                assertEquals(List.of(), monitor.getWarnings());
            } finally {
                monitor.stopModule();
            }
            assertEquals(0, robot.loop().lostFrames(), "frames that did not cross vcan0");
            drives = robot.applied().stream().filter(a -> a.application().behaviour() instanceof Behaviour.DriveForward).toList();
            System.out.printf(java.util.Locale.ROOT, "guest: %d applications, %d s simulated over vcan0 in %.0f s%n",
                    robot.applied().size(), robot.loop().steps() / 100, (System.nanoTime() - wall0) / 1e9);
            ApplicationSpace space = stub.getApplicationSpace(Behaviour.DriveForward.NAME);
            assertTrue(space.size() >= DRIVES, space.size() + " drive-forward sets");
            for (TrajectorySet s : space.getTrajectorySets()) {
                assertEquals(RobotStreams.all(true).size(), s.size(), s.getID() + " " + s.getTrajectoryIDs());
            }
            // The ground truth of every drive beside the recording, for GuestLearningIT to partition on
            // the host (in the emulated guest the partitioning alone took minutes).
            List<String> truth = new ArrayList<>();
            for (SimulatedRobot.Applied d : drives) {
                truth.add(d.application().beginMillis() + "\t" + d.truth());
            }
            Files.write(RECORDING.resolve(TRUTH), truth);
        } finally {
            UnicastRemoteObject.unexportObject(asm, true);
            asm.close();
            UnicastRemoteObject.unexportObject(registry, true);
            // candump's last line arrives when the guest schedules it: wait for the hard stop, bounded.
            long deadline = System.currentTimeMillis() + 10_000;
            while (System.currentTimeMillis() < deadline) {
                synchronized (dump) {
                    if (!dump.isEmpty() && dump.get(dump.size() - 1).endsWith(" 001#00000103FF0103FF")) {
                        break;
                    }
                }
                Thread.sleep(50);
            }
            Thread.sleep(200);
            candump.destroy();
            candump.waitFor();
        }
        List<String> frames;
        synchronized (dump) {
            frames = dump.stream().filter(l -> l.contains(" vcan0 ")).map(l -> l.substring(l.lastIndexOf(' ') + 1)).toList();
        }
        // The driver's SPEED_CM command at 30 cm/s on both sides (ω 0, anti-windup bit), byte-exact.
        long cruising = frames.stream().filter("001#0002001E001E0001"::equals).count();
        System.out.println("candump: " + frames.size() + " control frames, " + cruising + " at 30 cm/s");
        assertTrue(cruising > 50 * DRIVES, cruising + " SPEED_CM frames at 30 cm/s");
        assertEquals("001#00000103FF0103FF", frames.get(frames.size() - 1), "the last frame is the hard stop");
    }
}
