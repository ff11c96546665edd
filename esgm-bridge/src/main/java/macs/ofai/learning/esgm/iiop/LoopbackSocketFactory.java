package macs.ofai.learning.esgm.iiop;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.Socket;

import org.jacorb.orb.factory.AbstractSocketFactory;

/**
 * JacORB's plain socket factory ({@code jacorb.net.socket_factory}) of the bridge: plain IIOP
 * connects to loopback addresses only. A reference naming another host (however it was found: a
 * URL, a naming service, an IOR) is refused with an IOException that says why, unless the ORB was
 * made with the plain-IIOP opt-out, which does not use this factory.
 */
public final class LoopbackSocketFactory extends AbstractSocketFactory {

    private static InetAddress loopbackOnly(String host, int port) throws IOException {
        InetAddress a = InetAddress.getByName(host);
        if (!a.isLoopbackAddress()) {
            throw new IOException("plain IIOP to " + host + ":" + port + " refused: across hosts the ESGM is reached over"
                    + " TLS (a corbaloc:ssliop: URL and this JVM's TLS settings), or with PlainIiopOnNetwork on a closed"
                    + " lab network");
        }
        return a;
    }

    @Override
    public Socket createSocket(String host, int port) throws IOException {
        return new Socket(loopbackOnly(host, port), port);
    }

    @Override
    protected Socket doCreateSocket(String host, int port, int timeout) throws IOException {
        Socket s = new Socket();
        try {
            s.connect(new InetSocketAddress(loopbackOnly(host, port), port), timeout);
            return s;
        } catch (IOException e) {
            s.close();
            throw e;
        }
    }

    @Override
    public boolean isSSL(Socket socket) {
        return false;
    }
}
