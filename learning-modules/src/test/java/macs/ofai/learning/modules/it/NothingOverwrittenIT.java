package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.TreeMap;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;

/**
 * Issue 9's lost store, through the real config files in separate JVMs: after
 * config/ApplicationSpacesModuleEmpty.xml has stored sets and stopped cleanly, starting it again
 * refuses — naming the folder and the parameter that allows it — and leaves the store
 * byte-identical; config/ApplicationSpacesModuleLearned.xml then continues it.
 */
class NothingOverwrittenIT {

    @TempDir
    Path dir;

    private ModuleProcesses procs;

    @AfterEach
    void stop() {
        if (procs != null) {
            procs.close();
        }
    }

    private ApplicationSpacesModuleInterface lookup() throws Exception {
        return RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + procs.port() + "/ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class);
    }

    @Test
    void theEmptyModuleOverAStoreRefusesAndTheStoreStaysByteIdentical() throws Exception {
        Workspace.create(dir);
        procs = new ModuleProcesses(dir.resolve("logs"));
        procs.startRegistry();
        Path store = dir.resolve("var/applicationSpacesModules/learned");

        ModuleProcesses.Launched first = procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
        ApplicationSpacesModuleInterface module = lookup();
        for (int i = 0; i < 5; i++) {
            module.addTrajectorySet("push", TestSets.of("s" + i, 2, 20));
        }
        first.enter();
        assertEquals(0, first.waitFor(Duration.ofSeconds(60)), first.output());
        TreeMap<String, String> before = snapshot(store);

        ModuleProcesses.Launched again = procs.launch("empty-again", "macs.ofai.learning.modules.management.ModuleManager",
                Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml").toString());
        int status = again.waitFor(Duration.ofSeconds(60));
        assertNotEquals(0, status, again.output());
        assertTrue(again.output().contains(store.toString().replace("/var/", "/config/../var/"))
                || again.output().contains(store.toString()), again.output());
        assertTrue(again.output().contains("ExistingWriterLocation"), again.output());
        assertFalse(again.output().contains("Exception:"), "a message, no stack trace: " + again.output());
        assertEquals(before, snapshot(store), "the store is byte-identical");

        ModuleProcesses.Launched learned = procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleLearned.xml"));
        assertEquals(5, lookup().getNumberOfTrajectorySets("push"));
        learned.enter();
        assertEquals(0, learned.waitFor(Duration.ofSeconds(60)), learned.output());
    }

    private static TreeMap<String, String> snapshot(Path root) throws IOException {
        return macs.ofai.learning.io.IoTestData.snapshot(root);
    }
}
