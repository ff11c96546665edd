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
import macs.ofai.learning.parameters.Parameter;

/** Parameters read through their declarations, every error naming file, line and parameter; the filter's admissions. */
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

    static final Parameter<Integer> THRESHOLD = Parameter.integer("Threshold");
    static final Parameter<Long> THRESHOLD_LONG = Parameter.longInteger("Threshold");
    static final Parameter<Double> RATE = Parameter.decimal("Rate");
    static final Parameter<Boolean> FLAG = Parameter.flag("Flag");
    static final Parameter<Path> WHERE = Parameter.path("Where");

    @Test
    void typedDeclarationsReadTheValues() {
        ParameterProvider p = fromFile();
        assertEquals(4, THRESHOLD.get(p));
        assertEquals(4L, THRESHOLD_LONG.get(p));
        assertEquals(0.5, RATE.get(p));
        assertTrue(FLAG.get(p));
        assertEquals(Path.of("/x/data"), WHERE.get(p), "relative to the config file's folder");
        assertEquals(Optional.empty(), Parameter.integer("None").find(p));
        assertEquals(9, Parameter.integer("None").withDefault(9).get(p));
        assertEquals(Set.of("Threshold", "Rate", "Bad", "Flag", "Where"), p.names());
        assertEquals(java.util.List.of("Threshold", "Rate", "Bad", "Flag", "Where"), java.util.List.copyOf(p.names()));
    }

    @Test
    void errorsNameFileLineAndParameter() {
        ParameterProvider p = fromFile();
        ParameterException e = assertThrows(ParameterException.class, () -> Parameter.integer("Bad").get(p));
        assertEquals("/x/config/m.xml line 9: parameter Bad: 'four' is not an integer", e.getMessage());
        assertEquals("Bad", e.getParameter());
        e = assertThrows(ParameterException.class, () -> Parameter.string("Missing").required().get(p));
        assertEquals("/x/config/m.xml line 6: parameter Missing is missing from Parameters", e.getMessage());
        e = assertThrows(ParameterException.class, () -> Parameter.flag("Rate").get(p));
        assertTrue(e.getMessage().contains("line 8: parameter Rate: '0.5' is not true or false"), e.getMessage());
        e = assertThrows(ParameterException.class, () -> Parameter.decimal("Bad").get(p));
        assertTrue(e.getMessage().contains("parameter Bad"), e.getMessage());
        e = assertThrows(ParameterException.class, () -> Parameter.integer("Threshold", 5, 10).get(p));
        assertEquals("/x/config/m.xml line 7: parameter Threshold: 4 outside 5..10", e.getMessage());
        ParameterProvider code = ParameterProvider.of(Map.of("A", "x"), "Mod");
        e = assertThrows(ParameterException.class, () -> Parameter.longInteger("A").get(code));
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
