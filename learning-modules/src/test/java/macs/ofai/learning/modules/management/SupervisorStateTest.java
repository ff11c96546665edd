package macs.ofai.learning.modules.management;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The supervisor's state file as a record (issue 26 item 3): written and read back equal, refused by field. */
class SupervisorStateTest {
    @TempDir
    Path dir;

    @Test
    void readsBackWhatWasWritten() throws IOException {
        SupervisorState s = new SupervisorState("/lab/config/deployments/learning.xml", "learning",
                ProcessHandle.current().pid(), null, "127.0.0.1:1099", "2026-12-25T05:00:00Z", List.of(
                        new SupervisorState.Child("ApplicationSpacesModule", "macs.ofai.learning.modules.ApplicationSpacesModule",
                                ProcessHandle.current().pid(), "up", 2, null, "var/log/learning/1/ApplicationSpacesModule.log"),
                        new SupervisorState.Child("robot", "program macs.ofai.robot.esgm.Kurt2Robot", null, "finished", 0, 0,
                                "var/log/learning/1/robot.log")));
        Path f = dir.resolve("learning.json");
        Files.writeString(f, s.json());
        SupervisorState back = SupervisorState.read(f).orElseThrow();
        assertEquals(s, back);
        assertTrue(back.alive(), "this process is alive");
        assertTrue(back.child("ApplicationSpacesModule").orElseThrow().alive());
        assertFalse(back.child("robot").orElseThrow().alive(), "a child without a process is not alive");
        assertEquals(0, back.child("robot").orElseThrow().lastExit());
    }

    @Test
    void aFileThatIsNoStateIsNone() throws IOException {
        Path f = dir.resolve("x.json");
        assertTrue(SupervisorState.read(f).isEmpty(), "no file");
        Files.writeString(f, "{\"pid\": 12");
        assertTrue(SupervisorState.read(f).isEmpty(), "cut short");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> SupervisorState.parse("{\"pid\": \"12\"}"))
                .getMessage().contains("pid is not a whole number"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> SupervisorState.parse("{\"name\": \"x\"}"))
                .getMessage().contains("no pid"));
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> SupervisorState.parse("{\"pid\": 1, \"processes\": [{\"id\": 7}]}")).getMessage()
                .contains("id is not a string"));
    }
}
