package macs.ofai.tools;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import java.util.Set;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.TrajectorySet;

/** Typed parameters whose every error names file, line and parameter; the filter's admissions. */
class ParameterProviderTest {

    static ParameterProvider fromFile() {
        Map<String, ParameterProvider.Value> v = new LinkedHashMap<>();
        v.put("Threshold", new ParameterProvider.Value("\n   4\n  ", 7));
        v.put("Rate", new ParameterProvider.Value("0.5", 8));
        v.put("Bad", new ParameterProvider.Value("four", 9));
        v.put("Flag", new ParameterProvider.Value("TRUE", 10));
        v.put("Where", new ParameterProvider.Value("../data", 11));
        return new ParameterProvider(v, Path.of("/x/config/m.xml"), "T", "M", "127.0.0.1", 6);
    }

    @Test
    void typedGetters() {
        ParameterProvider p = fromFile();
        assertEquals(4, p.getInt("Threshold"));
        assertEquals(4L, p.getLong("Threshold"));
        assertEquals(0.5, p.getDouble("Rate"));
        assertTrue(p.getBoolean("Flag"));
        assertEquals(Path.of("/x/data"), p.getPath("Where"), "relative to the config file's folder");
        assertEquals(Optional.empty(), p.getOptionalInt("None"));
        assertEquals(9, p.getInt("None", 9));
        assertEquals(Set.of("Threshold", "Rate", "Bad", "Flag", "Where"), p.names());
        assertEquals(java.util.List.of("Threshold", "Rate", "Bad", "Flag", "Where"), java.util.List.copyOf(p.names()));
    }

    @Test
    void errorsNameFileLineAndParameter() {
        ParameterProvider p = fromFile();
        ParameterException e = assertThrows(ParameterException.class, () -> p.getInt("Bad"));
        assertEquals("/x/config/m.xml line 9: parameter Bad: 'four' is not an integer", e.getMessage());
        assertEquals("Bad", e.getParameter());
        e = assertThrows(ParameterException.class, () -> p.getString("Missing"));
        assertEquals("/x/config/m.xml line 6: parameter Missing is missing from Parameters", e.getMessage());
        e = assertThrows(ParameterException.class, () -> p.getBoolean("Rate"));
        assertTrue(e.getMessage().contains("line 8: parameter Rate: '0.5' is not true or false"), e.getMessage());
        e = assertThrows(ParameterException.class, () -> p.getDouble("Bad"));
        assertTrue(e.getMessage().contains("parameter Bad"), e.getMessage());
        ParameterProvider code = ParameterProvider.of(Map.of("A", "x"), "Mod");
        e = assertThrows(ParameterException.class, () -> code.getLong("A"));
        assertEquals("module Mod: parameter A: 'x' is not an integer", e.getMessage());
    }

    @Test
    void theFilterAdmitsTheProjectAndPlainJdkTypesOnly() {
        SerialFilter f = SerialFilter.INSTANCE;
        assertTrue(f.admits(TrajectorySet.class));
        assertTrue(f.admits(String.class));
        assertTrue(f.admits(java.util.TreeMap.class));
        assertTrue(f.admits(double[].class));
        assertTrue(f.admits(java.rmi.RemoteException.class));
        assertFalse(f.admits(evil.Payload.class));
        assertFalse(f.admits(java.util.PriorityQueue.class), "a comparator gadget carrier");
        assertFalse(f.admitsName("org.apache.commons.collections.functors.InvokerTransformer"));
        assertFalse(f.admitsName("com.sun.org.apache.xalan.internal.xsltc.trax.TemplatesImpl"));
        assertThrows(IllegalArgumentException.class, () -> f.admitPackage("java.lang"));
    }
}
