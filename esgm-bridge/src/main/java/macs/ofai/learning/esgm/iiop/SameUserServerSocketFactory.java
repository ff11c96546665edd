package macs.ofai.learning.esgm.iiop;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;

import macs.ofai.learning.modules.management.LocalPeers;

/**
 * JacORB's plain server socket factory ({@code jacorb.net.server_socket_factory}) for server ORBs
 * on loopback: their listening sockets hand JacORB only connections of this process's user
 * ({@link LocalPeers}), so that other users of the machine cannot read the ESGM's streams. On any
 * other address (a closed lab network, declared) a plain socket. Created by JacORB by name.
 */
public final class SameUserServerSocketFactory implements org.jacorb.orb.factory.ServerSocketFactory {

    @Override
    public ServerSocket createServerSocket(int port) throws IOException {
        return createServerSocket(port, 50, null);
    }

    @Override
    public ServerSocket createServerSocket(int port, int backlog) throws IOException {
        return createServerSocket(port, backlog, null);
    }

    @Override
    public ServerSocket createServerSocket(int port, int backlog, InetAddress ifAddress) throws IOException {
        if (ifAddress != null && ifAddress.isLoopbackAddress()) {
            return LocalPeers.sameUser(ifAddress, port, backlog);
        }
        ServerSocket s = new ServerSocket();
        s.setReuseAddress(true);
        s.bind(ifAddress == null ? new InetSocketAddress(port) : new InetSocketAddress(ifAddress, port), backlog);
        return s;
    }
}
