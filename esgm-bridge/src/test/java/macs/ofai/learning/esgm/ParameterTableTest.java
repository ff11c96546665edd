package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;

import macs.ofai.tools.ParameterTables;

/** esgm-bridge/README.md's parameter table is the one BehaviourMonitoringModuleESGM's declarations give. */
class ParameterTableTest {

    @Test
    void theReadmeTableIsTheDeclarations() throws IOException {
        Path readme = Path.of(System.getProperty("macs.root", "..")).resolve("esgm-bridge/README.md");
        assertEquals(List.of(BehaviourMonitoringModuleESGM.class.getName()), ParameterTables.modules(readme));
        List<ParameterTables.Mismatch> m = ParameterTables.check(readme);
        assertTrue(m.isEmpty(), () -> m + "\nrefresh with ParameterTables --write esgm-bridge/README.md "
                + "(esgm-bridge classes on the class path)");
    }
}
