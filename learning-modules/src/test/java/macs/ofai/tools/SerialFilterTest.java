package macs.ofai.tools;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InvalidClassException;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.PartitioningModule;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.partitioning.GraphPartitioner;

/** The per-stream bounds and the stub policy of {@link SerialFilter}, on streams made in this JVM. */
class SerialFilterTest {

    private static byte[] serialise(Object o) throws IOException {
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        try (ObjectOutputStream out = new ObjectOutputStream(b)) {
            out.writeObject(o);
        }
        return b.toByteArray();
    }

    private static Object read(byte[] bytes, int length) throws Exception {
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(bytes, 0, length))) {
            in.setObjectInputFilter(SerialFilter.forStream());
            return in.readObject();
        }
    }

    private static Object read(byte[] bytes) throws Exception {
        return read(bytes, bytes.length);
    }

    static Set<Object> serialDos(int depth) {
        Set<Object> root = new HashSet<>();
        Set<Object> s1 = root;
        Set<Object> s2 = new HashSet<>();
        for (int i = 0; i < depth; i++) {
            Set<Object> t1 = new HashSet<>();
            Set<Object> t2 = new HashSet<>();
            t1.add("foo");
            s1.add(t1);
            s1.add(t2);
            s2.add(t1);
            s2.add(t2);
            s1 = t1;
            s2 = t2;
        }
        return root;
    }

    @Test
    void aNestedHashSetBombIsRefusedByDepth() throws Exception {
        byte[] bomb = serialise(serialDos(45));
        assertTrue(bomb.length < 8000, bomb.length + " bytes");
        InvalidClassException e = assertThrows(InvalidClassException.class, () -> read(bomb));
        assertTrue(e.getMessage().contains("REJECTED"), e.getMessage());
        // within the depth bound the same structure is read (what the bound keeps cheap)
        assertEquals(serialDos(8).size(), ((Set<?>) read(serialise(serialDos(8)))).size());
    }

    @Test
    void legitimateGraphsFitTheBounds() throws Exception {
        var m = DemoData.module();
        var space = m.getApplicationSpace(DemoData.SPACE);
        GraphPartitioner p = new GraphPartitioner();
        p.partition(space);
        space.addPartitioner("GraphPartitioner", p);
        assertEquals(m, read(serialise(m)));
        assertEquals(p, read(serialise(p)));
        Throwable t = new IllegalStateException("root");
        for (int i = 0; i < 8; i++) {
            t = new RuntimeException("wrap " + i, t);
        }
        Throwable back = (Throwable) read(serialise(new java.rmi.ServerException("server", new Exception(t))));
        assertEquals("server; nested exception is: \n\tjava.lang.Exception: " + t, back.getMessage());
    }

    @Test
    void anArrayBeyondTheLimitIsRefusedBeforeItIsAllocated() throws Exception {
        byte[] claim = serialise(new double[1_000_000]);
        // the stream cut after the array's length, as a hostile peer sends it
        InvalidClassException e = assertThrows(InvalidClassException.class, () -> read(claim, 40));
        assertTrue(e.getMessage().contains("REJECTED"), e.getMessage());
        assertEquals(65_536, ((double[]) read(serialise(new double[65_536]))).length);
    }

    @Test
    void claimsMayNotRunFarAheadOfTheData() throws Exception {
        // arrays nested in arrays are all claimed before any of their elements arrive: five of
        // 65,536 references claim 1.25 MiB on a stream of a few hundred bytes
        Object[] nested = new Object[65_536];
        Object[] inner = nested;
        for (int i = 0; i < 4; i++) {
            Object[] next = new Object[65_536];
            inner[0] = next;
            inner = next;
        }
        byte[] bomb = serialise(nested);
        InvalidClassException e = assertThrows(InvalidClassException.class, () -> read(bomb));
        assertTrue(e.getMessage().contains("REJECTED"), e.getMessage());
        // the same claims one after another, each followed by its data, are read
        Object[] flat = new Object[5];
        for (int i = 0; i < flat.length; i++) {
            flat[i] = new double[65_536];
        }
        assertEquals(5, ((Object[]) read(serialise(flat))).length);
    }

    @Test
    void aTrajectorySetStreamIsBoundByTheSetsDocumentedMaximum() {
        assertTrue(TrajectorySet.MAX_SERIAL_BYTES < 128L << 20, "MAX_SERIAL_BYTES " + TrajectorySet.MAX_SERIAL_BYTES);
        assertTrue(SerialFilter.SET_REFERENCES >= 2L * TrajectorySet.MAX_SAMPLES);
    }

    @Test
    void theStubPolicyFollowsTheRemoteInterfaces() {
        assertEquals(Set.of(), SerialFilter.StubPolicy.of(ApplicationSpacesModule.class).types());
        assertEquals(Set.of(ApplicationSpacesModuleInterface.class), SerialFilter.StubPolicy.of(PartitioningModule.class).types());
    }

    @Test
    void platformNamespacesCannotBeAdmitted() {
        for (String p : List.of("java", "java.util", "javax", "jdk", "jdk.internal.misc", "sun", "sun.misc", "com",
                "com.sun", "com.sun.security.auth", "org", "org.w3c", "org.xml.sax", "org.omg.CORBA", "org.ietf",
                "org.jacorb", "macs", "netscape", "com.oracle", "org.jcp", "org.slf4j", "1bad", "a..b", "", "a.*.b")) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> SerialFilter.checkAdmissible(p), p);
            assertFalse(e.getMessage().isBlank());
        }
        for (String p : List.of("org.example.modules", "com.example", "net.example.*", "macs.ofai.extra", "de.ofai.macs")) {
            assertEquals(p.replace(".*", ""), SerialFilter.checkAdmissible(p));
        }
        assertFalse(SerialFilter.INSTANCE.admitsName("com.sun.security.auth.UserPrincipal"));
        assertThrows(IllegalArgumentException.class, () -> SerialFilter.INSTANCE.admitPackage("com"));
        assertFalse(SerialFilter.INSTANCE.admitsName("com.sun.security.auth.UserPrincipal"), "still refused");
        assertTrue(Arrays.stream(new String[] {"macs.ofai."}).allMatch(SerialFilter.INSTANCE.getAdmittedPackages()::contains));
    }
}
