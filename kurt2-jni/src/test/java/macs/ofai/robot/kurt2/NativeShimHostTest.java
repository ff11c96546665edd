package macs.ofai.robot.kurt2;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import macs.ofai.robot.testing.RequiredTools;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The shim loads from the jar's resources; where the kernel has no CAN, opening says EAFNOSUPPORT. */
class NativeShimHostTest {

    private static boolean kernelHasCan() {
        return Files.exists(Path.of("/proc/net/can"));
    }

    @BeforeEach
    void shimBuilt() {
        RequiredTools.requireShim();
    }

    @Test
    void loadsWithoutALibraryPath() {
        assertTrue(NativeShimHostTest.class.getResource("/" + NativeLibrary.RESOURCE_DIR + "/" + NativeLibrary.LIBRARY) != null,
                "the build did not place the shim as a resource");
        NativeLibrary.load();
        // errno numbers the Java side uses agree with the C library's.
        assertEquals(CanException.EAFNOSUPPORT, SocketCanNative.errnoOf("EAFNOSUPPORT"));
        assertEquals(CanException.ENETDOWN, SocketCanNative.errnoOf("ENETDOWN"));
        assertEquals(CanException.ENODEV, SocketCanNative.errnoOf("ENODEV"));
        assertEquals(CanException.ENOBUFS, SocketCanNative.errnoOf("ENOBUFS"));
        assertEquals(CanException.EBADF, SocketCanNative.errnoOf("EBADF"));
        assertEquals(CanException.EINVAL, SocketCanNative.errnoOf("EINVAL"));
    }

    @Test
    void openingFailsWithAClearException() {
        CanException e = assertThrows(CanException.class, () -> SocketCanBus.open("vcan0").close());
        if (kernelHasCan()) {
            // A kernel with CAN: this host's vcan0 may or may not exist; a name that cannot exist gives ENODEV.
            CanException nodev = assertThrows(CanException.class, () -> SocketCanBus.open("nosuchcan7").close());
            assertEquals("ENODEV", nodev.errnoName());
            return;
        }
        assertEquals("EAFNOSUPPORT", e.errnoName(), e.getMessage());
        assertEquals(CanException.EAFNOSUPPORT, e.errno());
        assertEquals("vcan0", e.interfaceName());
        assertTrue(e.getMessage().contains("EAFNOSUPPORT") && e.getMessage().contains("Address family not supported")
                && e.getMessage().contains("no CAN support") && e.getMessage().contains("socket(PF_CAN"), e.getMessage());
    }
}
