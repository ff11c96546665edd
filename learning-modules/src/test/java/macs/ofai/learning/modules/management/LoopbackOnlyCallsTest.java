package macs.ofai.learning.modules.management;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.ConnectException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;

import org.junit.jupiter.api.Test;

/**
 * A loopback-only module's plain RMI calls reach loopback endpoints only (issue 28, item 6):
 * {@code partition(stub, ...)} made such a module connect to any address the caller's stub named.
 */
class LoopbackOnlyCallsTest {

    @Test
    void connectionsElsewhereAreRefusedNamingTheAddress() throws Exception {
        RmiEndpoints.LoopbackOnlySocketFactory f = new RmiEndpoints.LoopbackOnlySocketFactory();
        ConnectException e = assertThrows(ConnectException.class, () -> f.createSocket("10.255.0.9", 1099));
        assertTrue(e.getMessage().contains("10.255.0.9:1099") && e.getMessage().contains("loopback"), e.getMessage());
        try (ServerSocket listener = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
                Socket s = f.createSocket("127.0.0.1", listener.getLocalPort())) {
            assertTrue(s.isConnected());
        }
    }
}
