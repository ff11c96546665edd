package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.io.internal.SetJournal;

/**
 * A revoked record (an add refused after its journal append: the layout could not be written) is
 * neither read nor replayed, and the records appended after it still are (issue 28, item 1: a
 * set refused for a full disk came back complete after recovery).
 */
class SetJournalRevokeTest {

    private static SetJournal.Entry entry(String set) {
        return new SetJournal.Entry("space", set, List.of(new SetJournal.TrajectoryFile("c",
                ("<trajectory of " + set + "/>").getBytes(StandardCharsets.UTF_8))));
    }

    @Test
    void aRevokedRecordIsPassedOverAndTheRestIsRead(@TempDir Path dir) throws Exception {
        Path module = dir.resolve("module");
        java.nio.file.Files.createDirectories(module);
        SetJournal journal = SetJournal.of(module);
        SetJournal.Receipt a = journal.append(entry("a"));
        SetJournal.Receipt b = journal.append(entry("b"));
        SetJournal.Receipt c = journal.append(entry("c"));
        journal.revoke(b);
        journal.applied(a, null);
        journal.applied(b, null);
        journal.applied(c, null);
        Map<String, Map<String, SetJournal.Entry>> read = SetJournal.read(module);
        assertEquals(Set.of("a", "c"), read.get("space").keySet());
        List<String> replayed = new java.util.ArrayList<>();
        SetJournal.recover(module, (e, forces) -> replayed.add(e.setFolder()));
        assertEquals(List.of("a", "c"), replayed);
    }
}
