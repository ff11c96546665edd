package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.rmi.RemoteException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicInteger;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;

/**
 * kill -9 of the ApplicationSpacesModule process in the middle of a stream of adds, repeated:
 * after each kill the store reads cleanly and holds every acknowledged TrajectorySet, and so does
 * the restarted module (first through config/ApplicationSpacesModuleEmpty.xml, which recovers
 * through its marker, then through ApplicationSpacesModuleLearned.xml, which reads the store itself).
 */
class CrashRecoveryIT {

    private static final String SPACE = "push";

    @TempDir
    Path dir;

    private ModuleProcesses procs;

    @AfterEach
    void stop() {
        if (procs != null) {
            procs.close();
        }
    }

    @Test
    void killedInTheMiddleOfAStreamLosesNothingAcknowledged() throws Exception {
        Workspace.create(dir);
        procs = new ModuleProcesses(dir.resolve("logs"));
        procs.startRegistry();
        Path store = dir.resolve("var/applicationSpacesModules/learned");
        Map<String, TrajectorySet> acknowledged = new ConcurrentHashMap<>();
        String[] configs = {"ApplicationSpacesModuleEmpty.xml", "ApplicationSpacesModuleEmpty.xml",
            "ApplicationSpacesModuleLearned.xml", "ApplicationSpacesModuleEmpty.xml"};
        for (int round = 0; round < configs.length; round++) {
            ModuleProcesses.Launched asm = procs.startModule(Workspace.config(dir, configs[round]));
            ApplicationSpacesModuleInterface module = lookup();
            assertAllThere(acknowledged, module, "after restart " + round);

            // stream adds from two clients; kill -9 when some have been acknowledged
            int r = round;
            AtomicInteger acks = new AtomicInteger();
            CountDownLatch enough = new CountDownLatch(1);
            List<Thread> clients = new ArrayList<>();
            for (int c = 0; c < 2; c++) {
                int client = c;
                Thread t = new Thread(() -> {
                    for (int i = 0; ; i++) {
                        TrajectorySet s = TestSets.of("r" + r + "-c" + client + "-" + i, 3, 40);
                        try {
                            module.addTrajectorySet(SPACE, s);
                        } catch (RemoteException e) {
                            return; // the module died: this set was not acknowledged
                        }
                        acknowledged.put(s.getID(), s);
                        if (acks.incrementAndGet() >= 25 + 5 * r) {
                            enough.countDown();
                        }
                    }
                });
                t.setDaemon(true);
                t.start();
                clients.add(t);
            }
            assertTrue(enough.await(120, java.util.concurrent.TimeUnit.SECONDS), procs.allOutput());
            asm.kill();
            for (Thread t : clients) {
                t.join(60_000);
                assertTrue(!t.isAlive(), "a client hung after the kill");
            }
            // the store reads cleanly right after the kill, and holds every acknowledged set
            ApplicationSpacesModule read = new ApplicationSpacesModuleFileReader().read(store);
            ApplicationSpace space = read.getApplicationSpace(SPACE);
            assertNotNull(space, "round " + round);
            for (TrajectorySet s : acknowledged.values()) {
                assertEquals(s, space.getTrajectorySet(s.getID()), "round " + round + ": " + s.getID());
            }
        }
        ModuleProcesses.Launched last = procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
        assertAllThere(acknowledged, lookup(), "at the end");
        last.enter();
        assertEquals(0, last.waitFor(Duration.ofSeconds(60)), last.output());
        ApplicationSpace saved = new ApplicationSpacesModuleFileReader().read(store).getApplicationSpace(SPACE);
        assertTrue(saved.getTrajectorySetIDs().containsAll(acknowledged.keySet()));
        System.out.println("CrashRecoveryIT: " + acknowledged.size() + " acknowledged sets over " + configs.length
                + " kills, all recovered");
    }

    private ApplicationSpacesModuleInterface lookup() throws Exception {
        return RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + procs.port() + "/ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class);
    }

    private static void assertAllThere(Map<String, TrajectorySet> acknowledged, ApplicationSpacesModuleInterface module,
            String when) throws RemoteException {
        if (acknowledged.isEmpty()) {
            return;
        }
        ApplicationSpace space = module.getApplicationSpace(SPACE);
        assertNotNull(space, when);
        for (TrajectorySet s : acknowledged.values()) {
            assertEquals(s, space.getTrajectorySet(s.getID()), when + ": " + s.getID());
        }
    }
}
