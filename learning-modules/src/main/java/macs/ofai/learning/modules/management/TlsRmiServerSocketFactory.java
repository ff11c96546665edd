package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.rmi.server.RMIServerSocketFactory;
import java.util.Objects;

/**
 * The server side of RMI over the deployment's TLS: listening sockets bound to one address (every
 * address where it is null) that accept only authenticated connections ({@link TlsServerSocket}).
 * Equal factories (same TLS, same address) let RMI share one port among the objects it exports.
 *
 * @param tls         the TLS to speak
 * @param bindAddress the address to listen on, or null for every address
 */
public record TlsRmiServerSocketFactory(DeploymentTls tls, String bindAddress) implements RMIServerSocketFactory {

    public TlsRmiServerSocketFactory {
        Objects.requireNonNull(tls, "tls");
    }

    @Override
    public ServerSocket createServerSocket(int port) throws IOException {
        return tls.listen(bindAddress == null ? null : InetAddress.getByName(bindAddress), port, 128);
    }
}
