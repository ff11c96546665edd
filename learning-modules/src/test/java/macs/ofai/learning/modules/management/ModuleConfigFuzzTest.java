package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import com.code_intelligence.jazzer.junit.FuzzTest;

import macs.ofai.tools.ParameterException;

/**
 * Fuzzes the LAModule config reader and ModuleManager's read test: any bytes as a config file are
 * read and checked (Type, parameters, the form of RegistryHost; no DNS lookups) or refused with a {@link ModuleConfigException}
 * or {@link ParameterException} naming file and line, never another exception. In a normal test
 * run the inputs in {@code ModuleConfigFuzzTestInputs/readsOrRefuses} (the project's configs and
 * findings) are replayed; {@code bin/fuzz ModuleConfigFuzzTest#readsOrRefuses 10m} fuzzes.
 */
class ModuleConfigFuzzTest {
    private static final Path FILE;

    static {
        try {
            FILE = Files.createTempFile("fuzz-config", ".xml");
            FILE.toFile().deleteOnExit();
        } catch (IOException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    @FuzzTest(maxDuration = "10m")
    void readsOrRefuses(byte[] input) throws IOException {
        Files.write(FILE, input);
        try {
            ModuleConfig c = ModuleConfigReader.read(FILE);
            Class<? extends java.rmi.Remote> type = ModuleManager.checkType(c);
            ModuleManager.checkParameters(c, type);
            RmiEndpoints.RegistryAddress.parse(c.registryHost()); // checkHost without the DNS lookup
        } catch (ModuleConfigException | ParameterException e) {
            if (!e.getMessage().contains(FILE.toString()) && !e.getMessage().startsWith("module ")) {
                throw new AssertionError("the message names no file: " + e.getMessage(), e);
            }
        } catch (IllegalArgumentException e) {
            // a RegistryHost that is no host[:port]: what checkHost reports as a config error
        }
    }
}
