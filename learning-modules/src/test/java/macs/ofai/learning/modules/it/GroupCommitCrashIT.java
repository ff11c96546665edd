package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.RemoteException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;

/**
 * Group commit under kill -9: eight clients add at once (their sets made durable in shared
 * batches of forces), some of them replacing one set again and again, and the
 * ApplicationSpacesModule process is killed with SIGKILL in the middle, three times. After each
 * kill the store reads cleanly and holds every acknowledged set exactly as sent; the replaced set
 * is one of the versions sent; and the restarted module holds them all.
 */
class GroupCommitCrashIT {

    private static final String SPACE = "group";
    private static final int CLIENTS = 8;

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
    void killedWhileEightClientsAddLosesNothingAcknowledged() throws Exception {
        Workspace.create(dir);
        procs = new ModuleProcesses(dir.resolve("logs"));
        procs.startRegistry();
        Path store = dir.resolve("var/applicationSpacesModules/learned");
        Map<String, TrajectorySet> acknowledged = new ConcurrentHashMap<>();
        Map<String, TrajectorySet> sentShared = new ConcurrentHashMap<>();
        for (int round = 0; round < 3; round++) {
            ModuleProcesses.Launched asm = procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
            ApplicationSpacesModuleInterface module = RmiEndpoints.ModuleURL
                    .parse("//127.0.0.1:" + procs.port() + "/ApplicationSpacesModule")
                    .lookup(ApplicationSpacesModuleInterface.class);
            for (TrajectorySet s : acknowledged.values()) {
                assertEquals(s, module.getTrajectorySet(SPACE, s.getID()), "round " + round + ": restarted module");
            }
            int r = round;
            AtomicInteger acks = new AtomicInteger();
            CountDownLatch enough = new CountDownLatch(1);
            List<Thread> clients = new ArrayList<>();
            for (int c = 0; c < CLIENTS; c++) {
                int client = c;
                Thread t = new Thread(() -> {
                    for (int i = 0; ; i++) {
                        boolean shared = client % 4 == 0 && i % 3 == 0;
                        TrajectorySet s = shared ? TestSets.of("shared", 1 + client % 3, 10 + i + 100 * r)
                                : TestSets.of("r" + r + "-c" + client + "-" + i, 3, 40);
                        if (shared) {
                            sentShared.put(s.getID() + "/" + client + "/" + i + "/" + r, s);
                        }
                        try {
                            module.addTrajectorySet(SPACE, s);
                        } catch (RemoteException e) {
                            return; // the module died: this set was not acknowledged
                        }
                        if (!shared) {
                            acknowledged.put(s.getID(), s);
                        }
                        if (acks.incrementAndGet() >= 60) {
                            enough.countDown();
                        }
                    }
                }, "client-" + c);
                t.setDaemon(true);
                t.start();
                clients.add(t);
            }
            assertTrue(enough.await(180, TimeUnit.SECONDS), procs.allOutput());
            asm.kill();
            for (Thread t : clients) {
                t.join(60_000);
                assertFalse(t.isAlive(), "a client hung after the kill");
            }
            ApplicationSpace space = new ApplicationSpacesModuleFileReader().read(store).getApplicationSpace(SPACE);
            assertNotNull(space, "round " + round);
            for (TrajectorySet s : acknowledged.values()) {
                assertEquals(s, space.getTrajectorySet(s.getID()), "round " + round + ": " + s.getID());
            }
            TrajectorySet shared = space.getTrajectorySet("shared");
            if (shared != null) {
                assertTrue(sentShared.containsValue(shared), "round " + round + ": the replaced set is one version sent");
            }
            assertEquals(List.of(), working(store), "round " + round + ": only hidden staging may remain, and the"
                    + " reader skipped it");
        }
        ModuleProcesses.Launched last = procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
        last.enter();
        assertEquals(0, last.waitFor(Duration.ofSeconds(60)), last.output());
        ApplicationSpace saved = new ApplicationSpacesModuleFileReader().read(store).getApplicationSpace(SPACE);
        assertTrue(saved.getTrajectorySetIDs().containsAll(acknowledged.keySet()));
        System.out.println("GroupCommitCrashIT: " + acknowledged.size() + " acknowledged sets from " + CLIENTS
                + " clients over 3 kills, all recovered");
    }

    /** Visible (non-hidden) entries of the store that are not a space folder: none may be. */
    private static List<String> working(Path store) throws java.io.IOException {
        TreeMap<String, String> odd = new TreeMap<>();
        try (Stream<Path> s = Files.list(store)) {
            s.filter(p -> !p.getFileName().toString().startsWith(".") && !Files.isDirectory(p))
                    .forEach(p -> odd.put(p.getFileName().toString(), ""));
        }
        return List.copyOf(odd.keySet());
    }
}
