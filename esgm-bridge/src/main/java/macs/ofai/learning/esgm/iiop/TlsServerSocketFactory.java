package macs.ofai.learning.esgm.iiop;

import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;

import macs.ofai.learning.modules.management.DeploymentTls;

/**
 * JacORB's SSL server socket factory ({@code jacorb.ssl.server_socket_factory}) for the
 * deployment's TLS: listening sockets that hand JacORB only connections whose peer authenticated
 * with a certificate of the deployment, refusals logged ({@link DeploymentTls#listen}). Created by
 * JacORB by name; JacORB also creates one in a client ORB with SSL support, which never listens.
 */
public final class TlsServerSocketFactory implements org.jacorb.orb.factory.ServerSocketFactory {

    private static DeploymentTls tls() throws IOException {
        return DeploymentTls.installed().orElseThrow(() -> new IOException("IIOP over TLS: this JVM has no TLS settings"));
    }

    @Override
    public ServerSocket createServerSocket(int port) throws IOException {
        return tls().listen(null, port, 50);
    }

    @Override
    public ServerSocket createServerSocket(int port, int backlog) throws IOException {
        return tls().listen(null, port, backlog);
    }

    @Override
    public ServerSocket createServerSocket(int port, int backlog, InetAddress ifAddress) throws IOException {
        return tls().listen(ifAddress, port, backlog);
    }
}
