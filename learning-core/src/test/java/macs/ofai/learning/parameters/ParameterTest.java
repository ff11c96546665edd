package macs.ofai.learning.parameters;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.Part;

/** One declaration per parameter: its type, default, range and the errors that name it. */
class ParameterTest {

    static ParameterSource of(String... kv) {
        java.util.LinkedHashMap<String, String> m = new java.util.LinkedHashMap<>();
        for (int i = 0; i < kv.length; i += 2) {
            m.put(kv[i], kv[i + 1]);
        }
        return ParameterSource.of(m);
    }

    static String error(Parameter<?> p, ParameterSource s) {
        return assertThrows(IllegalArgumentException.class, () -> p.get(s)).getMessage();
    }

    @Test
    void defaultsRequiredAndAbsent() {
        Parameter<Integer> hidden = Parameter.integer("HiddenUnits", 1, 4096).withDefault(8).description("units");
        assertEquals(8, hidden.get(of()));
        assertEquals(12, hidden.get(of("HiddenUnits", " 12 ")));
        assertEquals(Optional.empty(), hidden.find(of()));
        assertEquals("integer in 1..4096", hidden.typeDescription());
        assertEquals("8", hidden.defaultDescription());
        Parameter<String> part = Parameter.string("Part").required();
        assertEquals("parameter Part is missing", error(part, of()));
        assertEquals("required", part.defaultDescription());
        Parameter<String> opt = Parameter.string("Name").absentMeans("none");
        assertNull(opt.get(of()));
        assertEquals("none", opt.defaultDescription());
        assertThrows(IllegalArgumentException.class, () -> hidden.withDefault(0), "a default outside the range");
    }

    @Test
    void numbersArePlainDecimals() {
        Parameter<Integer> i = Parameter.integer("N");
        for (String bad : new String[] {"four", "0x10", "1e3", "1.0", "٣", "12L", "", "+", "99999999999"}) {
            assertThrows(IllegalArgumentException.class, () -> i.get(of("N", bad)), bad);
        }
        assertEquals(-7, i.get(of("N", "-7")));
        assertEquals("parameter N: 'four' is not an integer", error(i, of("N", "four")));
        Parameter<Double> d = Parameter.decimal("X");
        for (String bad : new String[] {"Infinity", "NaN", "1e400", "0x1p3", "1d", "2f", "١.٥", "1,5", "."}) {
            assertThrows(IllegalArgumentException.class, () -> d.get(of("X", bad)), bad);
        }
        assertEquals("parameter X: '1e400' is not a finite number", error(d, of("X", "1e400")));
        assertEquals(0.5, d.get(of("X", ".5")));
        assertEquals(-1e-4, d.get(of("X", "-1E-4")));
        assertEquals(3.0, d.get(of("X", "3.")));
        Parameter<Long> l = Parameter.longInteger("L", 0, Long.MAX_VALUE);
        assertEquals(Long.MAX_VALUE, l.get(of("L", "9223372036854775807")));
        assertEquals("parameter L: -1 outside 0..", error(l, of("L", "-1")));
    }

    @Test
    void rangesFlagsChoicesPathsLists() {
        Parameter<Double> rate = Parameter.decimal("Rate").within(v -> v > 0, "(0, ∞)");
        assertEquals("parameter Rate: 0 outside (0, ∞)", error(rate, of("Rate", "0")));
        assertEquals("number in (0, ∞)", rate.typeDescription());
        assertEquals(5, rate.require(5.0));
        assertEquals("parameter Rate: -1.0 outside (0, ∞)",
                assertThrows(IllegalArgumentException.class, () -> rate.require(-1.0)).getMessage());
        Parameter<Boolean> f = Parameter.flag("F");
        assertTrue(f.get(of("F", "TRUE")));
        assertEquals("parameter F: 'yes' is not true or false", error(f, of("F", "yes")));
        Parameter<Part> part = Parameter.choice("Part", Part.class);
        assertEquals(Part.POST, part.get(of("Part", "post")));
        assertEquals("parameter Part: 'AFTER' is not one of PRE, POST, DURING, COMPLETE",
                error(part, of("Part", "AFTER")));
        assertEquals("OLDEST", Parameter.choice("S", "OLDEST", "LATEST").get(of("S", "oldest")));
        ParameterSource inConfig = new ParameterSource() {
            @Override
            public Optional<String> value(String name) {
                return Optional.of("../data");
            }

            @Override
            public java.util.Set<String> names() {
                return java.util.Set.of("Where");
            }

            @Override
            public Path baseFolder() {
                return Path.of("/x/config");
            }

            @Override
            public IllegalArgumentException error(String name, String problem, Throwable cause) {
                return new IllegalArgumentException(name + ": " + problem, cause);
            }

            @Override
            public IllegalArgumentException missing(String name) {
                return new IllegalArgumentException(name + " missing");
            }
        };
        assertEquals(Path.of("/x/data"), Parameter.path("Where").get(inConfig));
        assertEquals(List.of("a", "b c"), Parameter.list("L").get(of("L", " a, ,b c ,")));
        assertEquals(List.of("x"), Parameter.list("L").withDefault(List.of("x")).get(of()));
    }

    @Test
    void parsedDefaultsAreReadAtEachUse() {
        Parameter<Integer> p = Parameter.integer("N").withDefaultText("42");
        assertEquals(42, p.get(of()));
        assertEquals("42", p.defaultDescription());
    }

    @Test
    void familiesAndGroups() {
        ParameterFamily<Double> t = ParameterFamily.of("Threshold:", "Threshold:<comparator>", ParameterType.decimal())
                .within(v -> v >= 0 && v <= 1, "[0, 1]");
        ParameterSource s = of("Threshold:A", "0.1", "Other", "x", "Threshold:", "5");
        assertEquals(Map.of("A", 0.1), t.read(s));
        assertFalse(t.matches("Threshold:"), "the prefix alone is no member");
        assertEquals("parameter Threshold:B: 1.5 outside [0, 1]",
                assertThrows(IllegalArgumentException.class, () -> t.read(of("Threshold:B", "1.5"))).getMessage());
        Parameter<Integer> a = Parameter.integer("A");
        ParameterGroup g = ParameterGroup.of("G", a).with(t);
        assertTrue(g.declares("A") && g.declares("Threshold:x") && !g.declares("B"));
        assertEquals(Optional.of("Threshold:A"), g.firstGiven(s));
        assertEquals(Optional.empty(), g.firstGiven(of("B", "1")));
        assertThrows(IllegalArgumentException.class, () -> g.check(of("A", "x")));
    }
}
