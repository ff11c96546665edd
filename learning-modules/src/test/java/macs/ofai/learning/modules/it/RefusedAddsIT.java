package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.RemoteException;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
import macs.ofai.learning.io.internal.SetJournal;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;

/**
 * A refused add leaves no trace (issue 28, item 1): a TrajectorySet refused as a case twin of a
 * stored one, and one refused because the device is full, are neither in the layout nor in the
 * journal — right after a kill -9 of the module's process, nor after its restart, which reads the
 * store and keeps every acknowledged set. And a stray folder (a case twin laid there by hand)
 * never stops the module from starting: it is passed over, and moved to the quarantine at the
 * first write.
 */
class RefusedAddsIT {

    private static final String SPACE = "push";

    @TempDir
    Path dir;

    private ModuleProcesses procs;
    private Path mounted;

    @AfterEach
    void stop() throws Exception {
        if (procs != null) {
            procs.close();
        }
        if (mounted != null) {
            new ProcessBuilder("umount", "-l", mounted.toString()).inheritIO().start().waitFor();
        }
    }

    private Path store() {
        return dir.resolve("var/applicationSpacesModules/learned");
    }

    private ApplicationSpacesModuleInterface start() throws Exception {
        procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
        return RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + procs.port() + "/ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class);
    }

    private void killModule() throws InterruptedException {
        for (ModuleProcesses.Launched l : procs.started()) {
            if (l.name().contains("ApplicationSpacesModule") && l.process().isAlive()) {
                l.kill();
            }
        }
    }

    /** Every folder and file name under the store, for "no trace" checks. */
    private List<String> namesUnder(Path p) throws IOException {
        List<String> out = new ArrayList<>();
        try (Stream<Path> s = Files.walk(p)) {
            s.forEach(x -> out.add(p.relativize(x).toString()));
        }
        return out;
    }

    @Test
    void aCaseTwinRefusedLeavesNothingAndTheStoreRestarts() throws Exception {
        Workspace.create(dir);
        procs = new ModuleProcesses(dir.resolve("logs"));
        procs.startRegistry();
        ApplicationSpacesModuleInterface module = start();
        TrajectorySet kept = TestSets.of("ts01", 3, 40);
        module.addTrajectorySet(SPACE, kept);
        Exception refused = assertThrows(Exception.class, () -> module.addTrajectorySet(SPACE, TestSets.of("TS01", 3, 40)));
        assertTrue(String.valueOf(refused.getMessage()).contains("only in case"), refused.toString());
        assertThrows(Exception.class, () -> module.addTrajectorySet("PUSH", TestSets.of("ts02", 3, 40)));
        killModule();

        // right after the kill: nothing of the refused sets on disk, in the layout or the journal
        for (String name : namesUnder(store())) {
            assertFalse(name.contains("TS01") || name.contains("PUSH") || name.contains("ts02"),
                    "a refused add left " + name + " in " + store());
        }
        for (Map<String, SetJournal.Entry> sets : SetJournal.read(store()).values()) {
            assertFalse(sets.keySet().stream().anyMatch(n -> n.equalsIgnoreCase("ts01") && !n.equals("ts01")),
                    "the journal holds the refused twin: " + sets.keySet());
        }
        ApplicationSpacesModule read = new ApplicationSpacesModuleFileReader().read(store());
        assertEquals(List.of(SPACE), List.copyOf(read.getApplicationSpaceIDs()));
        assertEquals(kept, read.getApplicationSpace(SPACE).getTrajectorySet("ts01"));
        assertNull(read.getApplicationSpace(SPACE).getTrajectorySet("TS01"));

        // the restarted module starts, holds the acknowledged set and nothing refused
        ApplicationSpacesModuleInterface again = start();
        ApplicationSpace space = again.getApplicationSpace(SPACE);
        assertEquals(List.of("ts01"), List.copyOf(space.getTrajectorySetIDs()));
        assertEquals(List.of(SPACE), List.copyOf(again.getApplicationSpaceIDs()));
    }

    /** Issue 29, item 1: one writer per store — a second module on the same writer location is refused before it reads. */
    @Test
    void aSecondWriterOfTheSameStoreIsRefusedNamingTheFirst() throws Exception {
        Workspace.create(dir);
        procs = new ModuleProcesses(dir.resolve("logs"));
        procs.startRegistry();
        ModuleProcesses.Launched first = procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
        ModuleProcesses.Launched second = procs.launch("second", macs.ofai.learning.modules.management.ModuleManager.class
                .getName(), Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml").toString());
        int status = second.waitFor(java.time.Duration.ofSeconds(60));
        String out = second.output();
        assertEquals(1, status, out);
        assertTrue(out.contains("is being written by another ApplicationSpacesModule (process " + first.process().pid()),
                out);
        assertFalse(out.contains("resumed from") || out.contains("recovered from"), "the second read the store: " + out);
        // the first is unharmed, and once it is gone (even by kill -9) the store is free again
        RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + procs.port() + "/ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class).addTrajectorySet(SPACE, TestSets.of("ts01", 3, 40));
        killModule();
        assertEquals(1, start().getNumberOfTrajectorySets(SPACE));
    }

    @Test
    void aStrayTwinLaidByHandIsPassedOverAndQuarantined() throws Exception {
        Workspace.create(dir);
        procs = new ModuleProcesses(dir.resolve("logs"));
        procs.startRegistry();
        ApplicationSpacesModuleInterface module = start();
        module.addTrajectorySet(SPACE, TestSets.of("ts01", 3, 40));
        killModule();
        // what an earlier version left: the twin's complete folder beside the acknowledged one
        Path space = store().resolve(SPACE);
        Path twin = space.resolve("TS01");
        copy(space.resolve("ts01"), twin);
        Files.setLastModifiedTime(twin, Files.getLastModifiedTime(space.resolve("ts01")).from(
                Files.getLastModifiedTime(space.resolve("ts01")).toMillis() + 60_000, java.util.concurrent.TimeUnit.MILLISECONDS));

        ApplicationSpacesModuleInterface again = start();
        assertEquals(List.of("ts01"), List.copyOf(again.getApplicationSpace(SPACE).getTrajectorySetIDs()));
        again.addTrajectorySet(SPACE, TestSets.of("ts03", 3, 40));
        assertFalse(Files.exists(twin), "the stray twin is still in the layout");
        Path quarantine = store().resolveSibling("learned.quarantine");
        try (Stream<Path> s = Files.walk(quarantine)) {
            assertTrue(s.anyMatch(p -> p.endsWith(Path.of(SPACE, "TS01"))), "not quarantined: " + namesUnder(quarantine));
        }
        String log = procs.allOutput();
        assertTrue(log.contains("stray folder") && log.contains("TS01"), "no warning names the stray folder:\n" + log);
    }

    @Test
    void aSetRefusedForAFullDeviceIsNotBroughtBackByRecovery() throws Exception {
        Workspace.create(dir);
        Path var = dir.resolve("var/applicationSpacesModules");
        Files.createDirectories(var);
        boolean ok = new ProcessBuilder("mount", "-t", "tmpfs", "-o", "size=24m", "tmpfs", var.toString())
                .inheritIO().start().waitFor() == 0;
        if (!ok && "true".equals(System.getenv("CI"))) {
            fail("CI=true: cannot mount a small tmpfs (needs root and util-linux's mount)");
        }
        assumeTrue(ok, "cannot mount a small tmpfs (needs root): the full-device test is skipped");
        mounted = var;
        procs = new ModuleProcesses(dir.resolve("logs"));
        procs.startRegistry();
        ApplicationSpacesModuleInterface module = start();
        List<TrajectorySet> acknowledged = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            TrajectorySet s = TestSets.of("before-" + i, 3, 40);
            module.addTrajectorySet(SPACE, s);
            acknowledged.add(s);
        }
        // the journal has its room already; fill the rest of the device
        Path filler = var.resolve("filler");
        byte[] block = new byte[64 << 10];
        try (OutputStream o = Files.newOutputStream(filler)) {
            while (true) {
                o.write(block);
            }
        } catch (IOException full) {
            // the device is full now
        }
        // adds go on until one is refused for the full device (a few may still fit in partial pages)
        TrajectorySet refusedSet = null;
        for (int i = 0; i < 200 && refusedSet == null; i++) {
            TrajectorySet s = TestSets.of("during-" + i, 3, 400);
            try {
                module.addTrajectorySet(SPACE, s);
                acknowledged.add(s);
            } catch (RemoteException e) {
                assertTrue(e.getMessage().contains("could not be stored"), e.toString());
                // told from a lost connection by its type (SetFeeder does so), not by its words
                assertTrue(macs.ofai.learning.modules.rmi.NotStoredException.in(e) != null, e.toString());
                refusedSet = s;
            }
        }
        assertNotNull(refusedSet, "no add was refused on a full device");
        killModule();
        String refusedID = refusedSet.getID();
        for (Map<String, SetJournal.Entry> sets : SetJournal.read(store()).values()) {
            assertFalse(sets.containsKey(refusedID), "the journal holds the refused set " + refusedID);
        }
        assertFalse(namesUnder(store()).stream().anyMatch(n -> n.contains(refusedID)),
                "the refused set left a folder: " + namesUnder(store()));
        // the user frees room; the restarted module recovers every acknowledged set and not the refused one
        Files.delete(filler);
        ApplicationSpacesModuleInterface again = start();
        ApplicationSpace space = again.getApplicationSpace(SPACE);
        assertNull(space.getTrajectorySet(refusedID), "recovery brought back the refused set " + refusedID);
        for (TrajectorySet s : acknowledged) {
            assertEquals(s, space.getTrajectorySet(s.getID()), s.getID());
        }
        assertEquals(acknowledged.size(), space.size());
        System.out.println("RefusedAddsIT: " + acknowledged.size() + " acknowledged, " + refusedID
                + " refused for the full device, absent after kill -9 and recovery");
    }

    private static void copy(Path from, Path to) throws IOException {
        try (Stream<Path> s = Files.walk(from)) {
            for (Path p : (Iterable<Path>) s::iterator) {
                Path t = to.resolve(from.relativize(p).toString());
                if (Files.isDirectory(p)) {
                    Files.createDirectories(t);
                } else {
                    Files.copy(p, t);
                }
            }
        }
    }
}
