package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.zip.CRC32C;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.StorageException;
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

    /** A record's magic, "MJR2": magic, payload length, CRC-32C, generation (8 bytes), payload. */
    private static final int MAGIC = 0x4D4A5232;

    private static int countRecords(byte[] all) {
        return recordEnds(all).size();
    }

    /** Where each record of the journal {@code all} ends, up to the first that is not one. */
    private static List<Integer> recordEnds(byte[] all) {
        ByteBuffer b = ByteBuffer.wrap(all);
        List<Integer> ends = new ArrayList<>();
        for (int at = 0; at + 20 <= all.length && b.getInt(at) == MAGIC; ) {
            at += 20 + b.getInt(at + 4);
            ends.add(at);
        }
        return ends;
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
        List<Integer> ends = recordEnds(all);
        int end = ends.get(ends.size() - 1);
        assertEquals(6, countRecords(all), "six records, then zeros");
        byte[] cut = Arrays.copyOf(all, Math.max(all.length, end + 20));
        System.arraycopy(all, 0, cut, end, 20); // the start of a record that was never finished
        Files.write(journal, cut);
        damageLayout(folder.resolve(CrashWriterMain.SPACE));
        ApplicationSpace space = reader.read(folder).getApplicationSpace(CrashWriterMain.SPACE);
        assertEquals(sets.size(), space.size());

        TrajectorySet next = CrashWriterMain.set(6);
        new ApplicationSpacesModuleFileWriter().writeTrajectorySet(CrashWriterMain.SPACE, next, folder);
        assertEquals(1, journals(folder).size(), "the old journal replayed and removed, a new one begun");
        assertFalse(journals(folder).contains(journal) && Arrays.equals(Files.readAllBytes(journal), cut),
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
    void journalsAreCheckpointedAsTheyGrowAndBeforeAWholeWrite(@TempDir Path dir) throws Throwable {
        Path folder = dir.resolve("module");
        withJournalBytes("200000", () -> {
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
        });
    }

    /** The records of the journal {@code all}, each whole (header and payload). */
    private static List<byte[]> records(byte[] all) {
        List<byte[]> out = new ArrayList<>();
        int at = 0;
        for (int end : recordEnds(all)) {
            out.add(Arrays.copyOfRange(all, at, end));
            at = end;
        }
        return out;
    }

    /** {@code record} as a valid record of generation {@code g}: the generation and checksum set. */
    private static byte[] reseal(byte[] record, long g) {
        byte[] r = record.clone();
        ByteBuffer b = ByteBuffer.wrap(r);
        b.putLong(12, g);
        CRC32C c = new CRC32C();
        c.update(r, 12, r.length - 12);
        b.putInt(8, (int) c.getValue());
        return r;
    }

    /** {@code record} in the first format, "MJR1": magic, length, CRC-32C of the payload, payload. */
    private static byte[] firstFormat(byte[] record) {
        byte[] payload = Arrays.copyOfRange(record, 20, record.length);
        CRC32C c = new CRC32C();
        c.update(payload);
        return ByteBuffer.allocate(12 + payload.length).putInt(0x4D4A5231).putInt(payload.length)
                .putInt((int) c.getValue()).put(payload).array();
    }

    private static byte[] concat(byte[]... parts) {
        ByteBuffer b = ByteBuffer.allocate(Arrays.stream(parts).mapToInt(x -> x.length).sum() + 4096);
        for (byte[] p : parts) {
            b.put(p);
        }
        return b.array(); // zeros after the records, as in a journal extended ahead
    }

    /** The records one writer journals for {@code sets}, in a folder of their own under {@code dir}. */
    private static List<byte[]> journaled(Path dir, String name, TrajectorySet... sets) throws IOException {
        Path folder = dir.resolve(name);
        ApplicationSpacesModuleFileWriter w = new ApplicationSpacesModuleFileWriter();
        for (TrajectorySet s : sets) {
            w.writeTrajectorySet(CrashWriterMain.SPACE, s, folder);
        }
        List<byte[]> r = records(Files.readAllBytes(journals(folder).get(0)));
        assertEquals(sets.length, r.size());
        return r;
    }

    @Test
    void aRecordOfAnotherGenerationEndsTheJournalForReadersAndForTheNextWriter(@TempDir Path dir) throws Exception {
        // what a reused journal file holds: its own generation's records, then what it held before
        byte[] v1 = journaled(dir, "a", CrashWriterMain.replaced(1)).get(0);
        byte[] v2 = journaled(dir, "b", CrashWriterMain.replaced(2)).get(0);
        Path folder = dir.resolve("module");
        write(folder, 2);
        Path journal = journals(folder).get(0);
        long g = Long.parseUnsignedLong(journal.getFileName().toString().substring(".journal-".length()), 16);
        List<byte[]> own = records(Files.readAllBytes(journal));
        Files.write(journal, concat(own.get(0), own.get(1), reseal(v2, g), reseal(v1, g + 7), reseal(v1, g - 1)));

        ApplicationSpace space = reader.read(folder).getApplicationSpace(CrashWriterMain.SPACE);
        assertEquals(CrashWriterMain.replaced(2), space.getTrajectorySet(CrashWriterMain.REPLACED),
                "the records of other generations after the journal's own are not read");
        assertEquals(3, space.size());

        Path copy = dir.resolve("copy");
        copyTree(folder, copy);
        new ApplicationSpacesModuleFileWriter().writeTrajectorySet(CrashWriterMain.SPACE, CrashWriterMain.set(9), copy);
        ApplicationSpace layout = new ApplicationSpaceFileReader().read(copy.resolve(CrashWriterMain.SPACE),
                CrashWriterMain.SPACE);
        assertEquals(CrashWriterMain.replaced(2), layout.getTrajectorySet(CrashWriterMain.REPLACED),
                "the next writer replays the journal's own records only");
        assertEquals(4, layout.size());
    }

    @Test
    void recordsOfTheFirstFormatAreStillRead(@TempDir Path dir) throws Exception {
        List<byte[]> r = journaled(dir, "a", CrashWriterMain.set(0), CrashWriterMain.set(1));
        Path folder = dir.resolve("module");
        copyTree(dir.resolve("a"), folder);
        Files.write(journals(folder).get(0), concat(firstFormat(r.get(0)), firstFormat(r.get(1))));
        delete(folder.resolve(CrashWriterMain.SPACE).resolve("set 0000")); // in the journal only
        ApplicationSpace space = reader.read(folder).getApplicationSpace(CrashWriterMain.SPACE);
        assertEquals(2, space.size());
        assertEquals(CrashWriterMain.set(0), space.getTrajectorySet(CrashWriterMain.set(0).getID()));

        new ApplicationSpacesModuleFileWriter().writeTrajectorySet(CrashWriterMain.SPACE, CrashWriterMain.set(2), folder);
        ApplicationSpace layout = new ApplicationSpaceFileReader().read(folder.resolve(CrashWriterMain.SPACE),
                CrashWriterMain.SPACE);
        assertEquals(CrashWriterMain.set(0), layout.getTrajectorySet(CrashWriterMain.set(0).getID()),
                "the next writer replays a journal of the first format");
        assertEquals(3, layout.size());
    }

    @Test
    void checkpointedJournalsAreReusedAndTheSetsReadBackEqual(@TempDir Path dir) throws Throwable {
        Path folder = dir.resolve("module");
        withJournalBytes("200000", () -> {
            ApplicationSpacesModuleFileWriter w = new ApplicationSpacesModuleFileWriter();
            w.writeTrajectorySet(CrashWriterMain.SPACE, CrashWriterMain.set(0), folder);
            Object first = Files.readAttributes(journals(folder).get(0), BasicFileAttributes.class).fileKey();
            String firstName = journals(folder).get(0).getFileName().toString();
            List<TrajectorySet> sets = new ArrayList<>(List.of(CrashWriterMain.set(0)));
            boolean reused = false;
            for (int i = 1; i < 400 && !reused; i++) {
                TrajectorySet s = i % 5 == 0 ? CrashWriterMain.replaced(i) : CrashWriterMain.set(i);
                w.writeTrajectorySet(CrashWriterMain.SPACE, s, folder);
                sets.removeIf(x -> x.getID().equals(s.getID()));
                sets.add(s);
                assertTrue(spares(folder).size() <= 2, "at most two spares: " + spares(folder));
                for (Path j : journals(folder)) {
                    if (!j.getFileName().toString().equals(firstName)
                            && first.equals(Files.readAttributes(j, BasicFileAttributes.class).fileKey())) {
                        reused = true;
                    }
                }
            }
            assertTrue(reused, "the first journal, checkpointed, became a later one");
            ApplicationSpace space = reader.read(folder).getApplicationSpace(CrashWriterMain.SPACE);
            assertEquals(sets.size(), space.size());
            for (TrajectorySet s : sets) {
                assertEquals(s, space.getTrajectorySet(s.getID()), s.getID());
            }
            Path copy = dir.resolve("copy");
            copyTree(folder, copy);
            assertEquals(space, reader.read(copy).getApplicationSpace(CrashWriterMain.SPACE));

            w.writeApplicationSpace(space, folder);
            assertEquals(List.of(), spares(folder), "a whole write deletes the spares");
            assertEquals(space, reader.read(folder).getApplicationSpace(CrashWriterMain.SPACE));
            // the next process's first write deletes what an earlier one kept
            new ApplicationSpacesModuleFileWriter().writeTrajectorySet(CrashWriterMain.SPACE, CrashWriterMain.set(500), copy);
            assertEquals(List.of(), spares(copy), "an earlier process's spares are deleted");
        });
    }

    /** A record of generation {@code g} whose payload names {@code space}, {@code set} and one file. */
    static byte[] record(long g, String space, String set, String trajectoryFolder, byte[] xml) throws IOException {
        ByteArrayOutputStream payload = new ByteArrayOutputStream();
        DataOutputStream d = new DataOutputStream(payload);
        d.writeUTF(space);
        d.writeUTF(set);
        d.writeInt(1);
        d.writeUTF(trajectoryFolder);
        d.writeInt(xml.length);
        d.write(xml);
        d.flush();
        byte[] p = payload.toByteArray();
        return reseal(ByteBuffer.allocate(20 + p.length).putInt(MAGIC).putInt(p.length).putInt(0).putLong(g).put(p).array(), g);
    }

    @Test
    void aRecordNamingAPathOutsideItsFolderIsRefusedNotReplayed(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        write(folder, 1);
        Path journal = journals(folder).get(0);
        long g = Long.parseUnsignedLong(journal.getFileName().toString().substring(".journal-".length()), 16);
        byte[] own = records(Files.readAllBytes(journal)).get(0);
        byte[] xml = "<x/>".getBytes(java.nio.charset.StandardCharsets.UTF_8);
        for (String[] names : new String[][] {{"..", "set", "c"}, {CrashWriterMain.SPACE, "../../outside", "c"},
                {CrashWriterMain.SPACE, "set", "../c"}, {CrashWriterMain.SPACE, ".hidden", "c"}}) {
            Path copy = dir.resolve("copy " + names[1].replace('/', '_') + names[2].replace('/', '_') + names[0].length());
            copyTree(folder, copy);
            Path j = copy.resolve(journal.getFileName());
            Files.write(j, concat(own, record(g, names[0], names[1], names[2], xml)));
            StorageException e = assertThrows(StorageException.class, () -> reader.read(copy));
            assertTrue(e.getMessage().contains(j.toString()) && e.getMessage().contains("byte " + own.length), e.getMessage());
            assertThrows(StorageException.class, () -> new ApplicationSpacesModuleFileWriter()
                    .writeTrajectorySet(CrashWriterMain.SPACE, CrashWriterMain.set(5), copy));
            assertTrue(Files.exists(j), "the journal is kept");
        }
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(List.of("module"), s.map(p -> p.getFileName().toString())
                    .filter(n -> !n.startsWith("copy ")).toList(), "nothing written beside the module folders");
        }
    }

    private static List<Path> spares(Path folder) throws IOException {
        try (Stream<Path> s = Files.list(folder)) {
            return s.filter(p -> p.getFileName().toString().startsWith(".spare-journal-")).sorted().toList();
        }
    }

    /** Runs {@code body} with journals of {@code bytes} bytes (the system property set, then restored). */
    private static void withJournalBytes(String bytes, Executable body) throws Throwable {
        String old = System.getProperty("macs.storage.journalBytes");
        System.setProperty("macs.storage.journalBytes", bytes);
        try {
            body.execute();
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
