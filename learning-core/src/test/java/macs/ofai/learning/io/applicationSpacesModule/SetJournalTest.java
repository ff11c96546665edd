package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileReader;

/**
 * The journal of single-set writes: a set acknowledged is in the journal, so that what a crash of
 * the whole machine may leave of its folder — empty files, no folder — does not matter to the
 * module reader; a record cut short by a kill is ignored; the next writer replays and removes the
 * journals a killed one left; and journals are checkpointed and deleted as they grow and before
 * every whole-folder write.
 */
class SetJournalTest {
    private final ApplicationSpacesModuleFileReader reader = new ApplicationSpacesModuleFileReader();

    private static List<Path> journals(Path folder) throws IOException {
        try (Stream<Path> s = Files.list(folder)) {
            return s.filter(p -> p.getFileName().toString().startsWith(".journal-")).sorted().toList();
        }
    }

    private static List<TrajectorySet> write(Path folder, int n) throws IOException {
        ApplicationSpacesModuleFileWriter w = new ApplicationSpacesModuleFileWriter();
        List<TrajectorySet> sets = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            TrajectorySet s = CrashWriterMain.set(i);
            w.writeTrajectorySet(CrashWriterMain.SPACE, s, folder);
            sets.add(s);
        }
        return sets;
    }

    private static int countRecords(byte[] all) {
        java.nio.ByteBuffer b = java.nio.ByteBuffer.wrap(all);
        int n = 0;
        for (int at = 0; at + 12 <= all.length && b.getInt(at) == 0x4D4A5231; at += 12 + b.getInt(at + 4)) {
            n++;
        }
        return n;
    }

    /** What a crash of the machine may leave of unforced folders: every file empty, one folder gone. */
    private static void damageLayout(Path space) throws IOException {
        try (Stream<Path> s = Files.walk(space)) {
            for (Path f : s.filter(p -> p.getFileName().toString().equals("trajectory.xml")).toList()) {
                Files.write(f, new byte[0], StandardOpenOption.TRUNCATE_EXISTING);
            }
        }
        delete(space.resolve("set 0003"));
    }

    private static void delete(Path root) throws IOException {
        IoTestData.deleteTree(root);
    }

    @Test
    void acknowledgedSetsAreReadFromTheJournalWhateverTheirFoldersHold(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        List<TrajectorySet> sets = write(folder, 8);
        assertEquals(1, journals(folder).size(), "the sets are in the journal until a checkpoint");
        damageLayout(folder.resolve(CrashWriterMain.SPACE));
        ApplicationSpace space = reader.read(folder).getApplicationSpace(CrashWriterMain.SPACE);
        assertEquals(sets.size(), space.size());
        for (TrajectorySet s : sets) {
            assertEquals(s, space.getTrajectorySet(s.getID()));
        }
        assertEquals(space, reader.readApplicationSpace(CrashWriterMain.SPACE, folder));
    }

    @Test
    void aRecordCutShortIsIgnoredAndTheNextWriterReplaysTheJournal(@TempDir Path dir) throws Exception {
        Path written = dir.resolve("written");
        List<TrajectorySet> sets = write(written, 6);
        // the journals and the damaged layout as a killed writer's machine left them, in a folder
        // this process has not written (so that its next write recovers it, as a new process does)
        Path folder = dir.resolve("module");
        copyTree(written, folder);
        Path journal = journals(folder).get(0);
        byte[] all = Files.readAllBytes(journal);
        // the records end where the zeros the journal is extended with begin
        java.nio.ByteBuffer b = java.nio.ByteBuffer.wrap(all);
        int end = 0;
        while (end + 12 <= all.length && b.getInt(end) == 0x4D4A5231) { // a record's magic, "MJR1"
            end += 12 + b.getInt(end + 4);
        }
        assertEquals(6, countRecords(all), "six records, then zeros");
        byte[] cut = java.util.Arrays.copyOf(all, Math.max(all.length, end + 20));
        System.arraycopy(all, 0, cut, end, 20); // the start of a record that was never finished
        Files.write(journal, cut);
        damageLayout(folder.resolve(CrashWriterMain.SPACE));
        ApplicationSpace space = reader.read(folder).getApplicationSpace(CrashWriterMain.SPACE);
        assertEquals(sets.size(), space.size());

        TrajectorySet next = CrashWriterMain.set(6);
        new ApplicationSpacesModuleFileWriter().writeTrajectorySet(CrashWriterMain.SPACE, next, folder);
        assertEquals(1, journals(folder).size(), "the old journal replayed and removed, a new one begun");
        assertFalse(journals(folder).contains(journal) && java.util.Arrays.equals(Files.readAllBytes(journal), cut),
                "the old journal is gone (a new one may have its name)");
        // the layout itself is whole again: read without the journal
        ApplicationSpace layout = new ApplicationSpaceFileReader().read(folder.resolve(CrashWriterMain.SPACE),
                CrashWriterMain.SPACE);
        for (TrajectorySet s : sets) {
            assertEquals(s, layout.getTrajectorySet(s.getID()), s.getID());
        }
        assertEquals(next, reader.read(folder).getApplicationSpace(CrashWriterMain.SPACE).getTrajectorySet(next.getID()));
    }

    @Test
    void journalsAreCheckpointedAsTheyGrowAndBeforeAWholeWrite(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        String old = System.getProperty("macs.storage.journalBytes");
        System.setProperty("macs.storage.journalBytes", "200000");
        try {
            List<TrajectorySet> sets = write(folder, 40);
            assertTrue(journals(folder).size() <= 3, "closed journals are checkpointed: " + journals(folder));
            ApplicationSpacesModuleFileWriter w = new ApplicationSpacesModuleFileWriter();
            ApplicationSpace space = reader.read(folder).getApplicationSpace(CrashWriterMain.SPACE);
            assertEquals(sets.size(), space.size());
            w.writeApplicationSpace(space, folder);
            assertEquals(List.of(), journals(folder), "a whole write checkpoints everything first");
            ApplicationSpace layout = new ApplicationSpaceFileReader().read(folder.resolve(CrashWriterMain.SPACE),
                    CrashWriterMain.SPACE);
            assertEquals(space, layout);
        } finally {
            if (old == null) {
                System.clearProperty("macs.storage.journalBytes");
            } else {
                System.setProperty("macs.storage.journalBytes", old);
            }
        }
    }

    private static void copyTree(Path from, Path to) throws IOException {
        IoTestData.copyTree(from, to);
    }
}
