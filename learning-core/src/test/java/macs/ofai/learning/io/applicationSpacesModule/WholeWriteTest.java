package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.demo.SyntheticSpaces;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.partitioning.GraphPartitioner;

/**
 * {@link ApplicationSpacesModuleFileWriter#beginWhole}: the sets are staged while the caller works
 * (the partitioning command partitions meanwhile), {@code finish} adds what the caller added to the
 * spaces' derived objects and puts the module in place, as {@code writeWhole} would have; closed
 * before, or failed, it leaves the folder as it was and no staging behind.
 */
class WholeWriteTest {
    private final ApplicationSpacesModuleFileReader reader = new ApplicationSpacesModuleFileReader();
    private final ApplicationSpacesModuleFileWriter writer = new ApplicationSpacesModuleFileWriter();

    private Path source(Path dir, int version) throws IOException {
        ApplicationSpacesModule m = new ApplicationSpacesModule("lift");
        m.addApplicationSpace(SyntheticSpaces.lift(40 + 10 * version, 4, 48, 0.01, version));
        Path source = dir.resolve("lift");
        writer.write(m, source);
        return source;
    }

    /** The module the command wrote from version 1 of the source, at {@code target}; read back. */
    private ApplicationSpacesModule existing(Path dir, Path target) throws IOException {
        writer.writeWhole(reader.read(source(dir, 1)), target, ExistingModule.REFUSE);
        return reader.read(target);
    }

    /**
     * {@code writeWhole} replacing {@code target} on another thread, which waits while a write of
     * this thread holds the folder; its result.
     */
    private Path writeFromAnotherThread(ApplicationSpacesModule m, Path target) throws Exception {
        return CompletableFuture.supplyAsync(() -> {
            try {
                return writer.writeWhole(m, target, ExistingModule.REPLACE);
            } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        }).get(60, TimeUnit.SECONDS);
    }

    private static List<Path> hidden(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(p -> p.getFileName().toString().startsWith(".")).sorted().toList();
        }
    }

    @Test
    void theSetsAreStagedWhileTheCallerPartitionsAndFinishAddsThePartitioner(@TempDir Path dir) throws Exception {
        Path source = source(dir, 1);
        ApplicationSpacesModule read = reader.read(source);
        ApplicationSpace space = read.getApplicationSpace("lift");
        Path target = dir.resolve("lift_new");
        Path backup;
        try (ApplicationSpacesModuleFileWriter.WholeWrite w = writer.beginWhole(read, target, ExistingModule.BACKUP)) {
            GraphPartitioner p = new GraphPartitioner(Part.POST);
            p.partition(space);
            space.addPartitioner("GraphPartitioner", p);
            assertFalse(Files.exists(target, LinkOption.NOFOLLOW_LINKS), "nothing in place before finish");
            backup = w.finish();
            assertThrows(IllegalStateException.class, w::finish, "finished twice");
        }
        assertNull(backup);
        ApplicationSpace back = reader.read(target).getApplicationSpace("lift");
        assertEquals(space, back, "the sets and the partitioner added after begin");
        assertNotNull(back.getPartitioner("GraphPartitioner"));
        assertEquals(LinkedTrajectoryFilesTest.inodes(source), LinkedTrajectoryFilesTest.inodes(target),
                "every unchanged trajectory file is linked");
        assertEquals(List.of(), hidden(dir), "no staging left");
    }

    @Test
    void anExistingModuleIsKeptAsABackupAtFinish(@TempDir Path dir) throws Exception {
        Path target = dir.resolve("lift_new");
        ApplicationSpacesModule old = existing(dir, target);
        ApplicationSpacesModule read = reader.read(source(dir, 2));
        Path backup;
        try (ApplicationSpacesModuleFileWriter.WholeWrite w = writer.beginWhole(read, target, ExistingModule.BACKUP)) {
            assertEquals(old, reader.read(target), "the old module stays in place while the new one is staged");
            backup = w.finish();
        }
        assertNotNull(backup);
        assertEquals(old, reader.read(backup));
        assertEquals(read, reader.read(target));
        assertEquals(List.of(), hidden(dir));
    }

    @Test
    void closedBeforeFinishLeavesTheOldModuleAndNoStaging(@TempDir Path dir) throws Exception {
        Path target = dir.resolve("lift_new");
        ApplicationSpacesModule old = existing(dir, target);
        ApplicationSpacesModule read = reader.read(source(dir, 2));
        RuntimeException failure = assertThrows(RuntimeException.class, () -> {
            try (ApplicationSpacesModuleFileWriter.WholeWrite w = writer.beginWhole(read, target, ExistingModule.REPLACE)) {
                throw new RuntimeException("the partitioning failed");
            }
        });
        assertEquals("the partitioning failed", failure.getMessage());
        assertEquals(old, reader.read(target), "the old module, untouched");
        assertEquals(List.of(), hidden(dir), "the staging is removed");
        // and the folder is free again: another thread may write it
        assertNull(writeFromAnotherThread(read, target));
        assertEquals(read, reader.read(target));
    }

    @Test
    void setsChangedSinceBeginAreRefusedAtFinishAndNothingIsWritten(@TempDir Path dir) throws Exception {
        Path source = source(dir, 1);
        ApplicationSpacesModule read = reader.read(source);
        ApplicationSpace space = read.getApplicationSpace("lift");
        Path target = dir.resolve("lift_new");
        try (ApplicationSpacesModuleFileWriter.WholeWrite w = writer.beginWhole(read, target, ExistingModule.REFUSE)) {
            TrajectorySet first = space.getTrajectorySetList().get(0);
            space.removeTrajectorySet(first.getID());
            IllegalStateException e = assertThrows(IllegalStateException.class, w::finish);
            assertTrue(e.getMessage().contains("changed while it was being written") && e.getMessage().contains(target.toString()),
                    e.getMessage());
        }
        assertFalse(Files.exists(target, LinkOption.NOFOLLOW_LINKS));
        assertEquals(List.of(), hidden(dir));
    }

    @Test
    void aFolderThatMayNotBeReplacedIsRefusedBeforeAnythingStarts(@TempDir Path dir) throws Exception {
        Path source = source(dir, 1);
        ApplicationSpacesModule read = reader.read(source);
        Path target = dir.resolve("lift_new");
        writer.writeWhole(read, target, ExistingModule.REFUSE);
        StorageException e = assertThrows(StorageException.class, () -> writer.beginWhole(read, target, ExistingModule.REFUSE));
        assertEquals(target.toString(), e.getFile());
        assertEquals(List.of(), hidden(dir));
        // the refusal let go of the folder
        assertNull(writeFromAnotherThread(read, target));
    }

    @Test
    void aFullDiskWhileStagingIsReportedByFinishAndLeavesNothing(@TempDir Path tmp) throws Exception {
        // a real full file system: a 2 MB tmpfs (root only; elsewhere skipped, under CI=true failed)
        Path mount = tmp.resolve("small");
        Files.createDirectories(mount);
        boolean mounted = IoTestData.mountSmallTmpfs(mount);
        if (!mounted && "true".equals(System.getenv("CI"))) {
            fail("CI=true: cannot mount a small tmpfs (needs root and util-linux's mount)");
        }
        assumeTrue(mounted, "cannot mount a small tmpfs (needs root): the full-disk test is skipped");
        try {
            ApplicationSpacesModule m = new ApplicationSpacesModule("big");
            m.addApplicationSpace(SyntheticSpaces.lift(60, 16, 256, 0.01, 1));
            Path target = mount.resolve("big");
            StorageException e;
            try (ApplicationSpacesModuleFileWriter.WholeWrite w = writer.beginWhole(m, target, ExistingModule.REFUSE)) {
                e = assertThrows(StorageException.class, w::finish);
            }
            assertNotNull(e.getFile(), e.getMessage());
            assertTrue(e.getFile().startsWith(target.toString()), e.getMessage());
            assertTrue(e.getMessage().contains("No space left on device"), e.getMessage());
            try (Stream<Path> s = Files.list(mount)) {
                assertEquals(List.of(), s.toList(), "no staging left behind");
            }
        } finally {
            IoTestData.umount(mount);
        }
    }
}
