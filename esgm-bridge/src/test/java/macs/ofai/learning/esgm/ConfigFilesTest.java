package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import macs.ofai.learning.modules.management.ModuleManager;

/** The shipped config files pass ModuleManager's read test and create test (-r, -c). */
class ConfigFilesTest {

    @ParameterizedTest
    @ValueSource(strings = {"BehaviourMonitoringModuleESGM.xml", "BehaviourMonitoringModuleESGMNaming.xml"})
    void readAndCreateTestsPass(String file) {
        Path config = Path.of(System.getProperty("macs.root", ".."), "config", file);
        for (String option : new String[] {"-r", "-c"}) {
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            int status = ModuleManager.run(new String[] {option, config.toString()}, new ByteArrayInputStream(new byte[0]),
                    new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
            assertEquals(ModuleManager.OK, status, option + " " + file + ": " + out.toString(StandardCharsets.UTF_8)
                    + err.toString(StandardCharsets.UTF_8));
        }
    }
}
