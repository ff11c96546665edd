package macs.ofai.learning.io.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The file-system sync that stands in for thousands of forces: used once per file system where it
 * is sound, and refused — the caller then forces each — where a mount lies below, the command is
 * missing or fails, or there are few targets.
 */
class FileSystemSyncTest {
    @TempDir
    Path dir;

    private List<Forces.Target> tree(Path root, int sets, int trajectories) throws Exception {
        List<Forces.Target> targets = new ArrayList<>();
        Files.createDirectory(root);
        targets.add(new Forces.Target(root, false));
        for (int s = 0; s < sets; s++) {
            Path set = Files.createDirectory(root.resolve("set " + s));
            targets.add(new Forces.Target(set, false));
            for (int t = 0; t < trajectories; t++) {
                Path tf = Files.createDirectory(set.resolve("t" + t));
                targets.add(new Forces.Target(tf, false));
                Path file = Files.writeString(tf.resolve("trajectory.xml"), "x");
                targets.add(new Forces.Target(file, true));
            }
        }
        return targets;
    }

    /** A sync command that records its arguments, then syncs. */
    private Path recordingSync(int exit) throws Exception {
        Path log = dir.resolve("calls");
        Path script = dir.resolve("sync-" + exit);
        Files.writeString(script, "#!/bin/sh\necho \"$@\" >> '" + log + "'\nsync \"$@\" || exit 3\nexit " + exit + "\n");
        Files.setPosixFilePermissions(script, PosixFilePermissions.fromString("rwxr-xr-x"));
        return script;
    }

    private List<String> calls() throws Exception {
        Path log = dir.resolve("calls");
        return Files.exists(log) ? Files.readAllLines(log) : List.of();
    }

    @Test
    void theTopFoldersAreThoseNoOtherTargetHolds() throws Exception {
        List<Forces.Target> targets = new ArrayList<>(tree(dir.resolve("a"), 3, 2));
        targets.add(new Forces.Target(dir.resolve("b-side"), false));
        targets.add(new Forces.Target(dir.resolve("a-b"), false));
        assertEquals(List.of(dir.resolve("a"), dir.resolve("b-side"), dir.resolve("a-b")), FileSystemSync.tops(targets));
    }

    @Test
    void manyTargetsOnOneFileSystemAreSyncedOnce() throws Exception {
        assumeTrue(System.getProperty("os.name").equals("Linux"), "file-system sync is used on Linux only");
        List<Forces.Target> targets = tree(dir.resolve("module_new"), 50, 4);
        targets.add(new Forces.Target(dir, false));
        assertTrue(FileSystemSync.syncAll(targets, 100, recordingSync(0).toString()));
        assertEquals(List.of("--file-system " + dir), calls());
    }

    @Test
    void fewTargetsAreLeftToTheCaller() throws Exception {
        List<Forces.Target> targets = tree(dir.resolve("m"), 2, 2);
        assertFalse(FileSystemSync.syncAll(targets, 100, recordingSync(0).toString()));
        assertFalse(FileSystemSync.syncAll(tree(dir.resolve("n"), 50, 4), 0, recordingSync(0).toString()));
        assertEquals(List.of(), calls());
    }

    @Test
    void aFailingOrMissingCommandLeavesItToTheCaller() throws Exception {
        assumeTrue(System.getProperty("os.name").equals("Linux"), "file-system sync is used on Linux only");
        List<Forces.Target> targets = tree(dir.resolve("m"), 50, 4);
        assertFalse(FileSystemSync.syncAll(targets, 100, recordingSync(1).toString()));
        assertEquals(1, calls().size());
        assertFalse(FileSystemSync.syncAll(targets, 100, dir.resolve("no such command").toString()));
        assertFalse(FileSystemSync.syncAll(List.of(new Forces.Target(dir.resolve("gone"), false)), 1,
                recordingSync(0).toString()));
    }

    @Test
    void aMountBelowTheTargetsLeavesItToTheCaller() throws Exception {
        assumeTrue(System.getProperty("os.name").equals("Linux"), "file-system sync is used on Linux only");
        Path root = dir.resolve("m");
        List<Forces.Target> targets = tree(root, 50, 4);
        Path below = root.resolve("set 3").resolve("mounted here");
        Files.createDirectory(below);
        Process mount = new ProcessBuilder("mount", "-t", "tmpfs", "none", below.toString()).redirectErrorStream(true).start();
        String out = new String(mount.getInputStream().readAllBytes());
        assumeTrue(mount.waitFor() == 0, "mounting a tmpfs needs root (mount said: " + out.strip() + ")");
        try {
            assertTrue(FileSystemSync.mountPoints().contains(below.toString()));
            assertFalse(FileSystemSync.syncAll(targets, 100, recordingSync(0).toString()));
            assertEquals(List.of(), calls());
        } finally {
            new ProcessBuilder("umount", below.toString()).inheritIO().start().waitFor();
        }
    }

    @Test
    void forcesStillForceEachWhereNoSyncIsUsed() throws Exception {
        Forces forces = new Forces();
        for (Forces.Target t : tree(dir.resolve("m"), 3, 3)) {
            if (t.file()) {
                forces.file(t.path());
            } else {
                forces.folder(t.path());
            }
        }
        forces.forceAll();
        assertEquals(0, forces.size());
    }
}
